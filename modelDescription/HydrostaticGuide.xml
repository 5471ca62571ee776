<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydrostaticGuide" guid="{823f6d50-7da1-b863-ca3b-d5940e513a1a}" description="Servo-controlled externally pressurised guide surface (Takeshita, Katsuki &amp; Komori 1964): nozzle-flapper detector, oil-film control valve and pocketed hydrostatic pad under a machine-tool table" author="hydroservo" version="0.1.0" generationTool="hydroservo 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="7">
  <ModelExchange modelIdentifier="HydrostaticGuide" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="HydrostaticGuide" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="kgf/cm2" factor="1.0197162129779282e-5"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1000000"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="cm" factor="100"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
      <DisplayUnit name="cm3/s" factor="1000000"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kgf" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
      <DisplayUnit name="mm2" factor="1000000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="cm3" factor="1000000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kgf/cm" factor="0.0010197162129779282"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N/m3">
      <BaseUnit kg="1" m="-2" s="-2"/>
      <DisplayUnit name="kgf/cm3" factor="1.0197162129779284e-7"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="Pa/m">
      <BaseUnit kg="1" m="-2" s="-2"/>
      <DisplayUnit name="kgf/cm2/cm" factor="1.0197162129779283e-7"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="s2">
      <BaseUnit s="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Physical events: end stops, contact, cavitation and pressure clamps"/>
    <Category name="logSolver" description="Internal integrator statistics per communication step"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: rejected calls and values, with the reason"/>
    <Category name="logStatusFatal" description="Fatal errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="z_ref" valueReference="1" description="Height of the standard straight surface (the closed-loop reference)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="w_guide" valueReference="2" description="Guide-surface height (waviness) under the pad: raises the guide, thins the film" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="F_ext" valueReference="3" description="External downward load on the table (added to its weight)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kgf" min="-10000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x_cam" valueReference="4" description="Open loop: flapper moved toward the nozzle by x (gap X = X0 - x), the paper&apos;s cam experiment (Fig. 5)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="p_S" valueReference="5" description="Supply pressure Ps (gauge)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="kgf/cm2" min="0" max="9806650" start="519752.45"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x_table" valueReference="6" description="Position of the pad along the guide (the FeedAxis&apos;s x_table), where the built-in waviness profile is looked up" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="closed_loop" valueReference="7" description="true: the nozzle senses the table against the standard straight surface (unity feedback, Fig. 2); false: the gap is driven by x_cam" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="extrapolate_w_guide" valueReference="8" description="When the host gives no input derivative (fmi2SetRealInputDerivatives), ramp w_guide over a step with the slope of its last two values, so the squeeze film sees the guide&apos;s motion; false = hold it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="compressible" valueReference="9" description="Oil compressibility in the pocket and both spool chambers (false = the paper&apos;s assumption vi)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="massless_spool" valueReference="10" description="Detector spool mass neglected (the paper&apos;s assumption i): the spool moves at the velocity that balances eq. (11) without inertia, a first-order detector; removes the mass mode (-1.36e5 1/s), so explicit-Euler Model Exchange is stable up to about 0.24 ms instead of 15 us; needs compressible = false" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="waviness_amplitude" valueReference="11" description="Built-in guide waviness, first component: w_profile(x) = a1*sin(2 pi x/lambda1) + a2*sin(2 pi x/lambda2) at x = x_table, added to w_guide; 0 = off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="waviness_wavelength" valueReference="12" description="Wavelength lambda1 of the first waviness component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" max="100" start="0.02"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="waviness_amplitude_2" valueReference="13" description="Built-in guide waviness, second component a2 (0 = off)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="waviness_wavelength_2" valueReference="14" description="Wavelength lambda2 of the second waviness component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" max="100" start="0.005"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rerun_recording" valueReference="15" description="Rerun recording of this instance: empty = off (or the HYDROSERVO_RERUN environment variable: a file X.rrd there becomes X.&lt;model&gt;.&lt;instance&gt;.&lt;pid&gt;.&lt;n&gt;.rrd for each recording of each instance), a path ending in .rrd = write that file, rerun+http://host:port/proxy = stream to a running viewer, both joined by ; (file.rrd;rerun+http://...) = the file always and the viewer while it listens" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rerun_recording_id" valueReference="16" description="Recording id: empty = a new one per instance; instances (or processes) given the same id and application end up in one recording when opened together" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="rerun_entity_root" valueReference="17" description="Prefix for every entity path of this instance (e.g. /run_b) so two runs in one recording plot over each other (the instances send no blueprint; the ready layouts are viewer/layouts/&lt;Model&gt;.rbl)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="rel_tol" valueReference="18" description="Relative tolerance of the internal Rosenbrock (RODAS4) integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="gamma" valueReference="19" description="Specific weight of the oil (Table 1: 9.10e-4 kgf/cm3); rho = gamma/g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" start="8924.051499999998"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="g_paper" valueReference="20" description="Gravity used for rho = gamma/g and the table mass m = mg/g (Table 1: 980 cm/s2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.8"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="eta" valueReference="21" description="Oil viscosity (Table 1: 1.40e-7 kgf.s/cm2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" start="0.013729310000000002"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="d1" valueReference="22" description="Fixed orifice 1 diameter, eq. (1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="alpha_1" valueReference="23" description="Flow coefficient of orifices 1 and 1&apos; (Table 1: alpha1 = alpha2 = 1.00)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="R20" valueReference="24" description="Outer radius of the nozzle land, eq. (2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.004"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="R2i" valueReference="25" description="Inner radius of the nozzle land (d2/2), eq. (2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0015"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="X0" valueReference="26" description="Nozzle-flapper gap at the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" start="8.999999999999999e-5"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="d1_prime" valueReference="27" description="Fixed orifice 1&apos; diameter (opposite spool face), eq. (8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0007000000000000001"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="d2_prime" valueReference="28" description="Fixed restrictor 2&apos; diameter (orifice of width pi*d2&apos;), eq. (9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.00145"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="X_prime" valueReference="29" description="Gap of restrictor 2&apos; (printed and used by the paper: 9.2e-3 cm; the balance at P20&apos; = 3.38 would give 6.4e-3 cm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" start="9.2e-5"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="alpha_2" valueReference="30" description="Flow coefficient of restrictor 2&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.5" start="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="A1" valueReference="31" description="Spool face area (measured, Table 1), eqs. (10), (11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" start="0.000265"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="k_spring" valueReference="32" description="Stiffness k of each of the two centring springs, eq. (11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="kgf/cm" start="10885.381499999998"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="m_spool" valueReference="33" description="Spool mass ms, eq. (11) (the paper neglects it, assumption i; 20 g keeps it far above the loop band)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="g" start="0.02"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="spool_leakage" valueReference="34" description="Laminar leakage conductance between the two spool chambers (0 = the paper&apos;s assumption iii)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="spool_stop" valueReference="35" description="Spool end stops at +-spool_stop from the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="a_port" valueReference="36" description="Width a of each of the two rectangular ports, eq. (20)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.006"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="Y0" valueReference="37" description="Port opening at the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" start="0.00012"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="R40" valueReference="38" description="Outer radius of the pad, eq. (21)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="R4i" valueReference="39" description="Pocket radius of the pad, eq. (21)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.015"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="H0" valueReference="40" description="Film thickness (lift) at the operating point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" start="0.0001"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="P30" valueReference="41" description="Measured pocket pressure at the operating point (load capacity (29) would give 1.45 kgf/cm2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="kgf/cm2" start="217707.63"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="weight_mg" valueReference="42" description="Table weight mg (Table 1: 43.1 kgf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kgf" start="422.666615"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="phi_lift" valueReference="43" description="Rise of the pocket pressure needed to carry the load per unit lift, eq. (30), Fig. 4 (36 kgf/cm2/cm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa/m" min="0" start="353039400"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="lift_stop" valueReference="44" description="Film thickness at which the table&apos;s retaining gib stops it lifting further (lift-off limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" start="0.0005"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="bulk_modulus" valueReference="45" description="Oil bulk modulus (compressible = true)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1400000000"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="V_pocket" valueReference="46" description="Oil volume of the pocket and its supply line (compressible = true)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="2e-5"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="V_spool" valueReference="47" description="Oil volume of each spool-face chamber (compressible = true)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="5e-6"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="P20" valueReference="48" description="Left spool-face pressure at the operating point, from the balance Q1 = Q2 at X0 (the paper prints 3.38 kgf/cm2)" causality="calculatedParameter" variability="fixed">
      <Real unit="Pa" displayUnit="kgf/cm2"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="P20_prime" valueReference="49" description="Right spool-face pressure at the operating point, from the balance Q1&apos; = Q2&apos;" causality="calculatedParameter" variability="fixed">
      <Real unit="Pa" displayUnit="kgf/cm2"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="spool_preload" valueReference="50" description="Spring preload A1*(P20 - P20&apos;) that centres the spool at the port opening Y0" causality="calculatedParameter" variability="fixed">
      <Real unit="N" displayUnit="kgf"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="alpha_3" valueReference="51" description="Port flow coefficient making Q3(Y0, P30) = Q4(H0, P30) (the paper prints 0.184)" causality="calculatedParameter" variability="fixed">
      <Real/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="kappa" valueReference="52" description="Mean-to-pocket pressure ratio Pm/P30 = mg/(A4*P30), eq. (28) (the paper prints 0.250)" causality="calculatedParameter" variability="fixed">
      <Real/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="lin_K1" valueReference="53" description="Linear theory at the operating point: detector gain K1, eq. (15)" causality="calculatedParameter" variability="fixed">
      <Real/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="lin_T1" valueReference="54" description="Linear theory: detector time constant T1, eq. (14)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="lin_A" valueReference="55" description="Linear theory: A of G2 = 1/(A s^2 + B s + C), eq. (33)" causality="calculatedParameter" variability="fixed">
      <Real unit="s2"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="lin_B" valueReference="56" description="Linear theory: B of G2, eq. (33)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="lin_C" valueReference="57" description="Linear theory: C of G2, eq. (33)" causality="calculatedParameter" variability="fixed">
      <Real/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="h_table" valueReference="58" description="Table height change from the operating point" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="v_table" valueReference="59" description="Table vertical velocity" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="H_film" valueReference="60" description="Oil-film thickness under the pad H = H0 + h - w_surface" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="w_surface" valueReference="61" description="Guide-surface height under the pad: w_guide + the built-in waviness profile at x_table" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="x_gap" valueReference="62" description="Nozzle-flapper gap X" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="y_spool" valueReference="63" description="Spool displacement from the operating point (port opening Y0 + y)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="P_2" valueReference="64" description="Nozzle-side spool face pressure P2, eqs. (1), (2)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="kgf/cm2"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="P_2b" valueReference="65" description="Opposite spool face pressure P2&apos;, eqs. (8), (9)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="kgf/cm2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="P_pocket" valueReference="66" description="Pocket pressure P3, eqs. (20), (21), (23)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="kgf/cm2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="Q_supply" valueReference="67" description="Total supply flow (detector orifices 1, 1&apos; and the ports)" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="Q_port" valueReference="68" description="Flow through the spool ports into the pocket Q3, eq. (20)" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="Q_film" valueReference="69" description="Flow out through the film Q4, eq. (21)" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="F_support" valueReference="70" description="Film force carrying the table A4*kappa*P3 (with the lift correction of Fig. 4)" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kgf"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="straightness_error" valueReference="71" description="Table height minus the standard straight surface (h - z_ref)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="state.h" valueReference="72" description="Table height h from the operating point" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="state.v_table" valueReference="73" description="Table velocity dh/dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="state.y" valueReference="74" description="Detector spool displacement y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="0.0001"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="state.v_spool" valueReference="75" description="Spool velocity dy/dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="state.P_2" valueReference="76" description="Detector chamber pressure P2 (a state only when compressible; else constant)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="100000"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="state.P_2b" valueReference="77" description="Detector chamber pressure P2&apos; (a state only when compressible; else constant)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="100000"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="state.P_3" valueReference="78" description="Pocket pressure P3 (a state only when compressible; else constant)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa" nominal="100000"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="der(state.h)" valueReference="79" description="Time derivative of state.h" causality="local" variability="continuous" initial="calculated">
      <Real derivative="72"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="der(state.v_table)" valueReference="80" description="Time derivative of state.v_table" causality="local" variability="continuous" initial="calculated">
      <Real derivative="73"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="der(state.y)" valueReference="81" description="Time derivative of state.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="74"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="der(state.v_spool)" valueReference="82" description="Time derivative of state.v_spool" causality="local" variability="continuous" initial="calculated">
      <Real derivative="75"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="der(state.P_2)" valueReference="83" description="Time derivative of state.P_2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="76"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="der(state.P_2b)" valueReference="84" description="Time derivative of state.P_2b" causality="local" variability="continuous" initial="calculated">
      <Real derivative="77"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="der(state.P_3)" valueReference="85" description="Time derivative of state.P_3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="78"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" dependencies="72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="2 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="2 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 4 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="79" dependencies="73" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="2 3 5 6 72 73 74 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 4 5 72 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 4 5 72 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 4 5 72 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="5 75 76 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="2 5 6 72 73 74 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="48" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="5 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
