/*
 * Shared by the C hosts (host.c, host3.c, loop_host.c): the FMU binary they
 * dlopen into `lib`, and LOAD(var, symbol), which dlsym's a symbol into a
 * function pointer without an object-to-function pointer cast (ISO C) and
 * clears `ok` when it is missing.
 */
#ifndef HYDROSERVO_DL_LOAD_H
#define HYDROSERVO_DL_LOAD_H

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

static void *lib;

static int load(void *fp, size_t size, const char *name)
{
    void *sym = dlsym(lib, name);
    if (!sym) {
        fprintf(stderr, "missing symbol %s: %s\n", name, dlerror());
        return 0;
    }
    if (size != sizeof sym) {
        fprintf(stderr, "function pointer size mismatch\n");
        return 0;
    }
    memcpy(fp, &sym, sizeof sym);
    return 1;
}

#define LOAD(var, name) ok &= load(&(var), sizeof(var), #name)

#endif
