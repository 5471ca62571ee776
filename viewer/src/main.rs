fn main() {
    println!("viewer: scenarios land with the Rerun logging issue; see README");
}
