<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydrostaticGuide" instantiationToken="{899447c8-5330-71ee-09c6-53502419b880}" description="Servo-controlled externally pressurised guide surface (Takeshita, Katsuki &amp; Komori 1964): nozzle-flapper detector, oil-film control valve and pocketed hydrostatic pad under a machine-tool table" author="hydroservo" version="0.1.0" generationTool="hydroservo 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="HydrostaticGuide" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HydrostaticGuide" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>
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
    <Float64 name="z_ref" valueReference="0" description="Height of the standard straight surface (the closed-loop reference)" causality="input" variability="continuous" unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    <Float64 name="w_guide" valueReference="1" description="Guide-surface height (waviness) under the pad: raises the guide, thins the film" causality="input" variability="continuous" unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    <Float64 name="F_ext" valueReference="2" description="External downward load on the table (added to its weight)" causality="input" variability="continuous" unit="N" displayUnit="kgf" min="-10000" max="100000" start="0"/>
    <Float64 name="x_cam" valueReference="3" description="Open loop: flapper moved toward the nozzle by x (gap X = X0 - x), the paper&apos;s cam experiment (Fig. 5)" causality="input" variability="continuous" unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    <Float64 name="p_S" valueReference="4" description="Supply pressure Ps (gauge)" causality="input" variability="continuous" unit="Pa" displayUnit="kgf/cm2" min="0" max="9806650" start="519752.45"/>
    <Float64 name="x_table" valueReference="5" description="Position of the pad along the guide (the FeedAxis&apos;s x_table), where the built-in waviness profile is looked up" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    <Boolean name="closed_loop" valueReference="6" description="true: the nozzle senses the table against the standard straight surface (unity feedback, Fig. 2); false: the gap is driven by x_cam" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="extrapolate_w_guide" valueReference="7" description="When the host gives no input derivative (fmi2SetRealInputDerivatives), ramp w_guide over a step with the slope of its last two values, so the squeeze film sees the guide&apos;s motion; false = hold it" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="compressible" valueReference="8" description="Oil compressibility in the pocket and both spool chambers (false = the paper&apos;s assumption vi)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="waviness_amplitude" valueReference="9" description="Built-in guide waviness, first component: w_profile(x) = a1*sin(2 pi x/lambda1) + a2*sin(2 pi x/lambda2) at x = x_table, added to w_guide; 0 = off" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    <Float64 name="waviness_wavelength" valueReference="10" description="Wavelength lambda1 of the first waviness component" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" max="100" start="0.02"/>
    <Float64 name="waviness_amplitude_2" valueReference="11" description="Built-in guide waviness, second component a2 (0 = off)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" min="-0.001" max="0.001" start="0"/>
    <Float64 name="waviness_wavelength_2" valueReference="12" description="Wavelength lambda2 of the second waviness component" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" max="100" start="0.005"/>
    <String name="rerun_recording" valueReference="13" description="Rerun recording of this instance: empty = off (or the HYDROSERVO_RERUN environment variable: a file X.rrd there becomes X.&lt;model&gt;.&lt;instance&gt;.&lt;pid&gt;.&lt;n&gt;.rrd for each recording of each instance), a path ending in .rrd = write that file, rerun+http://host:port/proxy = stream to a running viewer, both joined by ; (file.rrd;rerun+http://...) = the file always and the viewer while it listens" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="rerun_recording_id" valueReference="14" description="Recording id: empty = a new one per instance; instances (or processes) given the same id and application end up in one recording when opened together" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="rerun_entity_root" valueReference="15" description="Prefix for every entity path of this instance (e.g. /run_b) so two runs in one recording plot over each other (the instances send no blueprint; the ready layouts are viewer/layouts/&lt;Model&gt;.rbl)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="rel_tol" valueReference="16" description="Relative tolerance of the internal Rosenbrock (RODAS4) integrator" causality="parameter" variability="fixed" initial="exact" min="1e-12" max="0.1" start="1e-6"/>
    <Float64 name="gamma" valueReference="17" description="Specific weight of the oil (Table 1: 9.10e-4 kgf/cm3); rho = gamma/g" causality="parameter" variability="fixed" initial="exact" unit="N/m3" start="8924.051499999998"/>
    <Float64 name="g_paper" valueReference="18" description="Gravity used for rho = gamma/g and the table mass m = mg/g (Table 1: 980 cm/s2)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.8"/>
    <Float64 name="eta" valueReference="19" description="Oil viscosity (Table 1: 1.40e-7 kgf.s/cm2)" causality="parameter" variability="fixed" initial="exact" unit="Pa.s" start="0.013729310000000002"/>
    <Float64 name="d1" valueReference="20" description="Fixed orifice 1 diameter, eq. (1)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.001"/>
    <Float64 name="alpha_1" valueReference="21" description="Flow coefficient of orifices 1 and 1&apos; (Table 1: alpha1 = alpha2 = 1.00)" causality="parameter" variability="fixed" initial="exact" max="1.5" start="1"/>
    <Float64 name="R20" valueReference="22" description="Outer radius of the nozzle land, eq. (2)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.004"/>
    <Float64 name="R2i" valueReference="23" description="Inner radius of the nozzle land (d2/2), eq. (2)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.0015"/>
    <Float64 name="X0" valueReference="24" description="Nozzle-flapper gap at the operating point" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" start="8.999999999999999e-5"/>
    <Float64 name="d1_prime" valueReference="25" description="Fixed orifice 1&apos; diameter (opposite spool face), eq. (8)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.0007000000000000001"/>
    <Float64 name="d2_prime" valueReference="26" description="Fixed restrictor 2&apos; diameter (orifice of width pi*d2&apos;), eq. (9)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.00145"/>
    <Float64 name="X_prime" valueReference="27" description="Gap of restrictor 2&apos; (printed and used by the paper: 9.2e-3 cm; the balance at P20&apos; = 3.38 would give 6.4e-3 cm)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" start="9.2e-5"/>
    <Float64 name="alpha_2" valueReference="28" description="Flow coefficient of restrictor 2&apos;" causality="parameter" variability="fixed" initial="exact" max="1.5" start="1"/>
    <Float64 name="A1" valueReference="29" description="Spool face area (measured, Table 1), eqs. (10), (11)" causality="parameter" variability="fixed" initial="exact" unit="m2" displayUnit="cm2" start="0.000265"/>
    <Float64 name="k_spring" valueReference="30" description="Stiffness k of each of the two centring springs, eq. (11)" causality="parameter" variability="fixed" initial="exact" unit="N/m" displayUnit="kgf/cm" start="10885.381499999998"/>
    <Float64 name="m_spool" valueReference="31" description="Spool mass ms, eq. (11) (the paper neglects it, assumption i; 20 g keeps it far above the loop band)" causality="parameter" variability="fixed" initial="exact" unit="kg" displayUnit="g" start="0.02"/>
    <Float64 name="spool_leakage" valueReference="32" description="Laminar leakage conductance between the two spool chambers (0 = the paper&apos;s assumption iii)" causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0" start="0"/>
    <Float64 name="spool_stop" valueReference="33" description="Spool end stops at +-spool_stop from the operating point" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.001"/>
    <Float64 name="a_port" valueReference="34" description="Width a of each of the two rectangular ports, eq. (20)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.006"/>
    <Float64 name="Y0" valueReference="35" description="Port opening at the operating point" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" start="0.00012"/>
    <Float64 name="R40" valueReference="36" description="Outer radius of the pad, eq. (21)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.05"/>
    <Float64 name="R4i" valueReference="37" description="Pocket radius of the pad, eq. (21)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" start="0.015"/>
    <Float64 name="H0" valueReference="38" description="Film thickness (lift) at the operating point" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" start="0.0001"/>
    <Float64 name="P30" valueReference="39" description="Measured pocket pressure at the operating point (load capacity (29) would give 1.45 kgf/cm2)" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="kgf/cm2" start="217707.63"/>
    <Float64 name="weight_mg" valueReference="40" description="Table weight mg (Table 1: 43.1 kgf)" causality="parameter" variability="fixed" initial="exact" unit="N" displayUnit="kgf" start="422.666615"/>
    <Float64 name="phi_lift" valueReference="41" description="Rise of the pocket pressure needed to carry the load per unit lift, eq. (30), Fig. 4 (36 kgf/cm2/cm)" causality="parameter" variability="fixed" initial="exact" unit="Pa/m" min="0" start="353039400"/>
    <Float64 name="lift_stop" valueReference="42" description="Film thickness at which the table&apos;s retaining gib stops it lifting further (lift-off limit)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" start="0.0005"/>
    <Float64 name="bulk_modulus" valueReference="43" description="Oil bulk modulus (compressible = true)" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" start="1400000000"/>
    <Float64 name="V_pocket" valueReference="44" description="Oil volume of the pocket and its supply line (compressible = true)" causality="parameter" variability="fixed" initial="exact" unit="m3" displayUnit="cm3" start="2e-5"/>
    <Float64 name="V_spool" valueReference="45" description="Oil volume of each spool-face chamber (compressible = true)" causality="parameter" variability="fixed" initial="exact" unit="m3" displayUnit="cm3" start="5e-6"/>
    <Float64 name="P20" valueReference="46" description="Left spool-face pressure at the operating point, from the balance Q1 = Q2 at X0 (the paper prints 3.38 kgf/cm2)" causality="calculatedParameter" variability="fixed" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="P20_prime" valueReference="47" description="Right spool-face pressure at the operating point, from the balance Q1&apos; = Q2&apos;" causality="calculatedParameter" variability="fixed" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="spool_preload" valueReference="48" description="Spring preload A1*(P20 - P20&apos;) that centres the spool at the port opening Y0" causality="calculatedParameter" variability="fixed" unit="N" displayUnit="kgf"/>
    <Float64 name="alpha_3" valueReference="49" description="Port flow coefficient making Q3(Y0, P30) = Q4(H0, P30) (the paper prints 0.184)" causality="calculatedParameter" variability="fixed"/>
    <Float64 name="kappa" valueReference="50" description="Mean-to-pocket pressure ratio Pm/P30 = mg/(A4*P30), eq. (28) (the paper prints 0.250)" causality="calculatedParameter" variability="fixed"/>
    <Float64 name="lin_K1" valueReference="51" description="Linear theory at the operating point: detector gain K1, eq. (15)" causality="calculatedParameter" variability="fixed"/>
    <Float64 name="lin_T1" valueReference="52" description="Linear theory: detector time constant T1, eq. (14)" causality="calculatedParameter" variability="fixed" unit="s"/>
    <Float64 name="lin_A" valueReference="53" description="Linear theory: A of G2 = 1/(A s^2 + B s + C), eq. (33)" causality="calculatedParameter" variability="fixed" unit="s2"/>
    <Float64 name="lin_B" valueReference="54" description="Linear theory: B of G2, eq. (33)" causality="calculatedParameter" variability="fixed" unit="s"/>
    <Float64 name="lin_C" valueReference="55" description="Linear theory: C of G2, eq. (33)" causality="calculatedParameter" variability="fixed"/>
    <Float64 name="h_table" valueReference="56" description="Table height change from the operating point" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="v_table" valueReference="57" description="Table vertical velocity" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="H_film" valueReference="58" description="Oil-film thickness under the pad H = H0 + h - w_surface" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="w_surface" valueReference="59" description="Guide-surface height under the pad: w_guide + the built-in waviness profile at x_table" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="x_gap" valueReference="60" description="Nozzle-flapper gap X" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="y_spool" valueReference="61" description="Spool displacement from the operating point (port opening Y0 + y)" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="P_2" valueReference="62" description="Nozzle-side spool face pressure P2, eqs. (1), (2)" causality="output" variability="continuous" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="P_2b" valueReference="63" description="Opposite spool face pressure P2&apos;, eqs. (8), (9)" causality="output" variability="continuous" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="P_pocket" valueReference="64" description="Pocket pressure P3, eqs. (20), (21), (23)" causality="output" variability="continuous" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="Q_supply" valueReference="65" description="Total supply flow (detector orifices 1, 1&apos; and the ports)" causality="output" variability="continuous" unit="m3/s" displayUnit="L/min"/>
    <Float64 name="Q_port" valueReference="66" description="Flow through the spool ports into the pocket Q3, eq. (20)" causality="output" variability="continuous" unit="m3/s" displayUnit="L/min"/>
    <Float64 name="Q_film" valueReference="67" description="Flow out through the film Q4, eq. (21)" causality="output" variability="continuous" unit="m3/s" displayUnit="L/min"/>
    <Float64 name="F_support" valueReference="68" description="Film force carrying the table A4*kappa*P3 (with the lift correction of Fig. 4)" causality="output" variability="continuous" unit="N" displayUnit="kgf"/>
    <Float64 name="straightness_error" valueReference="69" description="Table height minus the standard straight surface (h - z_ref)" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="state.h" valueReference="70" description="Table height h from the operating point" causality="local" variability="continuous" initial="calculated" unit="m" nominal="1e-5"/>
    <Float64 name="state.v_table" valueReference="71" description="Table velocity dh/dt" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="0.001"/>
    <Float64 name="state.y" valueReference="72" description="Detector spool displacement y" causality="local" variability="continuous" initial="calculated" unit="m" nominal="0.0001"/>
    <Float64 name="state.v_spool" valueReference="73" description="Spool velocity dy/dt" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="0.001"/>
    <Float64 name="state.P_2" valueReference="74" description="Detector chamber pressure P2 (a state only when compressible; else constant)" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="100000"/>
    <Float64 name="state.P_2b" valueReference="75" description="Detector chamber pressure P2&apos; (a state only when compressible; else constant)" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="100000"/>
    <Float64 name="state.P_3" valueReference="76" description="Pocket pressure P3 (a state only when compressible; else constant)" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="100000"/>
    <Float64 name="der(state.h)" valueReference="77" description="Time derivative of state.h" causality="local" variability="continuous" initial="calculated" derivative="70"/>
    <Float64 name="der(state.v_table)" valueReference="78" description="Time derivative of state.v_table" causality="local" variability="continuous" initial="calculated" derivative="71"/>
    <Float64 name="der(state.y)" valueReference="79" description="Time derivative of state.y" causality="local" variability="continuous" initial="calculated" derivative="72"/>
    <Float64 name="der(state.v_spool)" valueReference="80" description="Time derivative of state.v_spool" causality="local" variability="continuous" initial="calculated" derivative="73"/>
    <Float64 name="der(state.P_2)" valueReference="81" description="Time derivative of state.P_2" causality="local" variability="continuous" initial="calculated" derivative="74"/>
    <Float64 name="der(state.P_2b)" valueReference="82" description="Time derivative of state.P_2b" causality="local" variability="continuous" initial="calculated" derivative="75"/>
    <Float64 name="der(state.P_3)" valueReference="83" description="Time derivative of state.P_3" causality="local" variability="continuous" initial="calculated" derivative="76"/>
    <Float64 name="event_indicator[1]" valueReference="84" description="H - H_contact (table touching down on the guide below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[2]" valueReference="85" description="lift_stop - H (table at its lift stop below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[3]" valueReference="86" description="y_stop - y (detector spool at its +stop below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[4]" valueReference="87" description="y_stop + y (detector spool at its -stop below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[5]" valueReference="88" description="P2 - p_vacuum (compressible only)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[6]" valueReference="89" description="P2&apos; - p_vacuum (compressible only)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[7]" valueReference="90" description="P3 - p_vacuum (compressible only)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="time" valueReference="91" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="56" dependencies="70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="57" dependencies="70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="58" dependencies="1 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="59" dependencies="1 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="60" dependencies="0 3 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="61" dependencies="70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="62" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="63" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="64" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="65" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="66" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="67" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="68" dependencies="0 1 2 3 4 5 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="69" dependencies="0 70 71 72 73 74 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="77" dependencies="71" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="78" dependencies="1 2 4 5 70 71 72 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="79" dependencies="73" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="80" dependencies="0 3 4 70 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="81" dependencies="0 3 4 70 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="82" dependencies="4 73 74 75" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="83" dependencies="1 4 5 70 71 72 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <EventIndicator valueReference="84"/>
    <EventIndicator valueReference="85"/>
    <EventIndicator valueReference="86"/>
    <EventIndicator valueReference="87"/>
    <EventIndicator valueReference="88"/>
    <EventIndicator valueReference="89"/>
    <EventIndicator valueReference="90"/>
  </ModelStructure>
</fmiModelDescription>
