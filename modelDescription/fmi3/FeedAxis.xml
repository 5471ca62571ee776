<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FeedAxis" instantiationToken="{a4d44004-8843-dbd4-ac9f-087cc80f9820}" description="Hydraulic machine-tool feed axis: double-acting cylinder with compressible oil, table on a hydrostatic guide, NC position loop (P with velocity feed-forward) and trapezoidal move generator; drives the ServoValve" author="hydroservo" version="0.1.0" generationTool="hydroservo 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FeedAxis" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="FeedAxis" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true"/>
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
    <Unit name="A">
      <BaseUnit A="1"/>
      <DisplayUnit name="mA" factor="1000"/>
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/(s.A)">
      <BaseUnit m="1" s="-1" A="-1"/>
      <DisplayUnit name="mm/s/mA" factor="1"/>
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
  <DefaultExperiment startTime="0" stopTime="6" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="x_cmd" valueReference="1" description="External position command from the NC (used when use_profile = false); velocity feed-forward takes its rate from fmi2SetRealInputDerivatives or the last two values" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-10" max="10" start="0.25"/>
    <Float64 name="Q_A" valueReference="2" description="Flow from the valve into chamber A (the chamber at x = 0; positive into the cylinder)" causality="input" variability="continuous" unit="m3/s" displayUnit="L/min" min="-0.01" max="0.01" start="0"/>
    <Float64 name="Q_B" valueReference="3" description="Flow from the valve into chamber B (the chamber at x = stroke; positive into the cylinder)" causality="input" variability="continuous" unit="m3/s" displayUnit="L/min" min="-0.01" max="0.01" start="0"/>
    <Float64 name="F_cut" valueReference="4" description="Cutting force along the axis; positive opposes positive motion (acts on the table as -F_cut)" causality="input" variability="continuous" unit="N" displayUnit="kgf" min="-100000" max="100000" start="0"/>
    <Float64 name="K_v" valueReference="5" description="Position loop gain [1/s] (velocity per following error): i_cmd = (K_v*(x_ref - x) + velocity_feedforward*v_ref)/K_q; 0 opens the loop" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0" max="1000" start="20"/>
    <Float64 name="velocity_feedforward" valueReference="6" description="Fraction of the reference velocity fed forward (0 = pure P loop, following error v/K_v; 1 = full feed-forward)" causality="parameter" variability="tunable" initial="exact" min="0" max="1" start="0"/>
    <Boolean name="use_profile" valueReference="7" description="true: the built-in trapezoidal move from x0 to x_target is the position reference; false: the input x_cmd is" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <String name="rerun_recording" valueReference="8" description="Rerun recording of this instance: empty = off (or the HYDROSERVO_RERUN environment variable: a file X.rrd there becomes X.&lt;model&gt;.&lt;instance&gt;.&lt;pid&gt;.&lt;n&gt;.rrd for each recording of each instance), a path ending in .rrd = write that file, rerun+http://host:port/proxy = stream to a running viewer, both joined by ; (file.rrd;rerun+http://...) = the file always and the viewer while it listens" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="rerun_recording_id" valueReference="9" description="Recording id: empty = a new one per instance; instances (or processes) given the same id and application end up in one recording when opened together" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="rerun_entity_root" valueReference="10" description="Prefix for every entity path of this instance (e.g. /run_b) so two runs in one recording plot over each other (the instances send no blueprint; the ready layouts are viewer/layouts/&lt;Model&gt;.rbl)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="rel_tol" valueReference="11" description="Relative tolerance of the internal Rosenbrock (RODAS4) integrator" causality="parameter" variability="fixed" initial="exact" min="1e-12" max="0.1" start="1e-6"/>
    <Float64 name="x_target" valueReference="12" description="End point of the built-in move (within the stroke)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.3"/>
    <Float64 name="feed_rate" valueReference="13" description="Feed rate: the cruise speed of the trapezoidal move (a short move peaks below it)" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="mm/s" max="2" start="0.01"/>
    <Float64 name="accel" valueReference="14" description="Acceleration and deceleration of the trapezoidal move" causality="parameter" variability="fixed" initial="exact" unit="m/s2" max="100" start="0.1"/>
    <Float64 name="move_start" valueReference="15" description="Time the built-in move starts (the reference rests at x0 before)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1000000" start="0"/>
    <Float64 name="K_q" valueReference="16" description="Velocity gain of valve and cylinder [m/(s.A)], table speed per ampere: ServoValve rated flow 10 L/min at 20 mA over A_A = 10 cm2 (recompute when the areas change)" causality="parameter" variability="fixed" initial="exact" unit="m/(s.A)" max="10000" start="8.333333333333334"/>
    <Float64 name="i_max" valueReference="17" description="Saturation of the valve current command, +-i_max (the ServoValve&apos;s full scale)" causality="parameter" variability="fixed" initial="exact" unit="A" displayUnit="mA" max="0.05" start="0.02"/>
    <Float64 name="A_A" valueReference="18" description="Piston area on the A side (pressure p_A pushes the table towards +x)" causality="parameter" variability="fixed" initial="exact" unit="m2" displayUnit="cm2" max="1" start="0.001"/>
    <Float64 name="A_B" valueReference="19" description="Piston area on the B side (annulus; equal to A_A for the symmetric double-rod cylinder)" causality="parameter" variability="fixed" initial="exact" unit="m2" displayUnit="cm2" max="1" start="0.001"/>
    <Float64 name="stroke" valueReference="20" description="Stroke L: end stops at x = 0 (A-end) and x = L (B-end)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" max="10" start="0.5"/>
    <Float64 name="V_A0" valueReference="21" description="Dead volume of chamber A (at x = 0) including the line to the valve: V_A = V_A0 + A_A*x" causality="parameter" variability="fixed" initial="exact" unit="m3" displayUnit="cm3" max="1" start="0.0001"/>
    <Float64 name="V_B0" valueReference="22" description="Dead volume of chamber B (at x = L) including the line to the valve: V_B = V_B0 + A_B*(L - x)" causality="parameter" variability="fixed" initial="exact" unit="m3" displayUnit="cm3" max="1" start="0.0001"/>
    <Float64 name="bulk_modulus" valueReference="23" description="Effective bulk modulus of the oil in the chambers and lines" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" max="100000000000" start="1400000000"/>
    <Float64 name="C_i" valueReference="24" description="Internal (cross-piston) laminar leakage conductance, Q_Li = C_i*(p_A - p_B); the default gives the hydraulic damping ratio 0.1" causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0" max="1e-6" start="5e-12"/>
    <Float64 name="C_e" valueReference="25" description="External laminar leakage conductance of each chamber to tank (gauge 0), Q_Le = C_e*p" causality="parameter" variability="fixed" initial="exact" unit="m3/(s.Pa)" min="0" max="1e-6" start="0"/>
    <Float64 name="p_init" valueReference="26" description="Initial mean chamber pressure (half the ServoValve&apos;s 70 kgf/cm2 supply); p_A, p_B start at it, balanced against the initial F_cut" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="kgf/cm2" min="0" max="98066500" start="3432327.5"/>
    <Float64 name="stop_stiffness" valueReference="27" description="Contact stiffness of the end stops (critically damped against the moving mass)" causality="parameter" variability="fixed" initial="exact" unit="N/m" max="1000000000000" start="1000000000"/>
    <Float64 name="x0" valueReference="28" description="Initial table (piston) position from the A-end (within the stroke); the move starts here" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.25"/>
    <Float64 name="M" valueReference="29" description="Moving mass: table, workpiece, piston and rod" causality="parameter" variability="fixed" initial="exact" unit="kg" max="100000" start="200"/>
    <Float64 name="eta" valueReference="30" description="Oil viscosity in the guide film (the HydrostaticGuide&apos;s Table 1: 1.40e-7 kgf.s/cm2)" causality="parameter" variability="fixed" initial="exact" unit="Pa.s" max="10" start="0.013729310000000002"/>
    <Float64 name="A_film" valueReference="31" description="Sheared land area of the hydrostatic guide pads: film friction F = eta*A_film*v/h_film" causality="parameter" variability="fixed" initial="exact" unit="m2" displayUnit="cm2" max="100" start="0.03"/>
    <Float64 name="h_film" valueReference="32" description="Guide film thickness (the HydrostaticGuide&apos;s H0)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="um" max="0.01" start="9.999999999999999e-5"/>
    <Float64 name="F_coulomb" valueReference="33" description="Coulomb (sliding) friction of the cylinder seals; 0 = the hydrostatic ideal" causality="parameter" variability="fixed" initial="exact" unit="N" displayUnit="kgf" min="0" max="100000" start="0"/>
    <Float64 name="F_stribeck" valueReference="34" description="Breakaway friction above F_coulomb, fading with speed: (F_coulomb + F_stribeck*exp(-(v/v_stribeck)^2))*tanh(v/v_creep)" causality="parameter" variability="fixed" initial="exact" unit="N" displayUnit="kgf" min="0" max="100000" start="0"/>
    <Float64 name="v_stribeck" valueReference="35" description="Stribeck velocity: the breakaway excess fades over this speed" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="mm/s" max="1" start="0.001"/>
    <Float64 name="v_creep" valueReference="36" description="Regularisation speed of the Coulomb/Stribeck friction (creep speed when it holds the table)" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="mm/s" max="1" start="9.999999999999999e-6"/>
    <Float64 name="F_normal_extra" valueReference="37" description="Vertical load on the guide besides the table weight (workpiece, clamping; negative subtracts, e.g. -weight_mg of a guide model that counts its own weight)" causality="parameter" variability="fixed" initial="exact" unit="N" displayUnit="kgf" min="-1000000" max="1000000" start="0"/>
    <Float64 name="cut_normal_ratio" valueReference="38" description="Vertical (guide) component of the cutting force per unit F_cut" causality="parameter" variability="fixed" initial="exact" min="-2" max="2" start="0.3"/>
    <Float64 name="F_cut_step" valueReference="39" description="Built-in cut: this force is added to the input F_cut from t_cut_step on (for hosts without a signal source, e.g. an SSP run); 0 = off" causality="parameter" variability="fixed" initial="exact" unit="N" displayUnit="kgf" min="-1000000" max="1000000" start="0"/>
    <Float64 name="t_cut_step" valueReference="40" description="Time at which F_cut_step starts (a step inside a communication step is integrated exactly)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="1000000" start="0"/>
    <Float64 name="lin_f_h" valueReference="41" description="Hydraulic natural frequency at x0: sqrt(beta*(A_A^2/V_A + A_B^2/V_B)/M)/(2 pi) (= sqrt(4 beta A^2/(V_t M))/(2 pi) at mid-stroke, symmetric)" causality="calculatedParameter" variability="fixed" unit="Hz"/>
    <Float64 name="lin_zeta_h" valueReference="42" description="Damping ratio of the hydraulic mode at x0 from leakage and film friction (valve blocked); an ideal-valve P loop is stable for K_v &lt; 2 zeta omega_h" causality="calculatedParameter" variability="fixed"/>
    <Float64 name="i_cmd" valueReference="43" description="Valve current command (to the ServoValve&apos;s i_diff), saturated at +-i_max" causality="output" variability="continuous" unit="A" displayUnit="mA"/>
    <Float64 name="p_A" valueReference="44" description="Chamber A pressure (gauge, not below absolute vacuum; to the valve&apos;s p_A)" causality="output" variability="continuous" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="p_B" valueReference="45" description="Chamber B pressure (gauge, not below absolute vacuum; to the valve&apos;s p_B)" causality="output" variability="continuous" unit="Pa" displayUnit="kgf/cm2"/>
    <Float64 name="x_table" valueReference="46" description="Table (piston) position from the A-end" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="v_table" valueReference="47" description="Table velocity" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="following_error" valueReference="48" description="Following error x_ref - x_table" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="x_ref" valueReference="49" description="Position reference: the trapezoidal move or x_cmd" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="v_ref" valueReference="50" description="Reference velocity: of the trapezoidal move, or the rate of x_cmd" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="F_normal" valueReference="51" description="Vertical load handed to the guide: M*g + F_normal_extra + cut_normal_ratio*(F_cut + the built-in F_cut_step once on)" causality="output" variability="continuous" unit="N" displayUnit="kgf"/>
    <Float64 name="F_cut_total" valueReference="52" description="Cutting force acting on the table: the input F_cut plus the built-in F_cut_step once on" causality="output" variability="continuous" unit="N" displayUnit="kgf"/>
    <Float64 name="F_friction" valueReference="53" description="Friction on the table, opposing v: guide film shear plus Coulomb/Stribeck" causality="output" variability="continuous" unit="N" displayUnit="kgf"/>
    <Float64 name="F_stop" valueReference="54" description="End-stop contact force on the piston (positive pushes towards +x; 0 off the stops)" causality="output" variability="continuous" unit="N" displayUnit="kgf"/>
    <Float64 name="state.x" valueReference="55" description="Table position x from the A-end" causality="local" variability="continuous" initial="calculated" unit="m" nominal="0.001"/>
    <Float64 name="state.v" valueReference="56" description="Table velocity dx/dt" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="0.001"/>
    <Float64 name="state.p_A" valueReference="57" description="Chamber A pressure" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="100000"/>
    <Float64 name="state.p_B" valueReference="58" description="Chamber B pressure" causality="local" variability="continuous" initial="calculated" unit="Pa" nominal="100000"/>
    <Float64 name="der(state.x)" valueReference="59" description="Time derivative of state.x" causality="local" variability="continuous" initial="calculated" derivative="55"/>
    <Float64 name="der(state.v)" valueReference="60" description="Time derivative of state.v" causality="local" variability="continuous" initial="calculated" derivative="56"/>
    <Float64 name="der(state.p_A)" valueReference="61" description="Time derivative of state.p_A" causality="local" variability="continuous" initial="calculated" derivative="57"/>
    <Float64 name="der(state.p_B)" valueReference="62" description="Time derivative of state.p_B" causality="local" variability="continuous" initial="calculated" derivative="58"/>
    <Float64 name="event_indicator[1]" valueReference="63" description="x (table on the A-end stop below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[2]" valueReference="64" description="stroke - x (table on the B-end stop below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[3]" valueReference="65" description="p_A - p_vacuum (chamber A cavitating below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="event_indicator[4]" valueReference="66" description="p_B - p_vacuum (chamber B cavitating below 0)" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="time" valueReference="67" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="43" dependencies="1 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="44" dependencies="55 56 57 58" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies="55 56 57 58" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="55 56 57 58" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="47" dependencies="55 56 57 58" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="1 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="1 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="50" dependencies="1 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="4 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="52" dependencies="4 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="53" dependencies="55 56 57 58" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="54" dependencies="55 56 57 58" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="59" dependencies="56" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="60" dependencies="4 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="61" dependencies="2 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="62" dependencies="3 55 56 57 58" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="41" dependencies="5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="1 4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="1 4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="1 4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="1 4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="53" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="55" dependencies="5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="56" dependencies="5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="57" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="61" dependencies="2 4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="62" dependencies="3 4 5 6 7 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="63"/>
    <EventIndicator valueReference="64"/>
    <EventIndicator valueReference="65"/>
    <EventIndicator valueReference="66"/>
  </ModelStructure>
</fmiModelDescription>
