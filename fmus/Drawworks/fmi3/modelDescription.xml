<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Drawworks" instantiationToken="{90443b8e-fec6-8424-ae24-4995b1ad82e2}"
  description="Drawworks of a land rig: hook load and the driller's lever in, hook position and velocity out"
  generationTool="drawworks 0.1.0" version="0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Drawworks" needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true"
    providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="ft" factor="3.280839895"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="m/h" factor="3600"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="rpm" factor="9.549296585513721"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/><DisplayUnit name="kW" factor="0.001"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"/>
    <Unit name="m/(s.N)"><BaseUnit kg="-1" s="1"/></Unit>
    <Unit name="m/(s2.N)"><BaseUnit kg="-1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Force" quantity="Force" unit="N" displayUnit="kN"/>
    <EnumerationType name="ControlMode">
      <Item name="speed_command" value="1" description="The driller's lever: hook_speed_command"/>
      <Item name="autodriller" value="2" description="The autodriller pays out line to hold wob_setpoint, at most rop_limit"/>
    </EnumerationType>
    <EnumerationType name="HeaveCompensation">
      <Item name="none" value="1" description="None: the hook moves with the rig floor"/>
      <Item name="passive" value="2" description="A gas spring between travelling block and hook (compensator_*)"/>
      <Item name="active" value="3" description="The drum against the measured heave (heave_measurement_lag, heave_compensation_bandwidth), within the motor's limits"/>
    </EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="2001" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="hook_load" valueReference="1" description="Hook load of the string: force of the string alone on the hook, down (the travelling equipment is the drawworks' own); negative, the string's top in compression pushes the hook up (a top drive made up on the string: the travelling equipment rests on it, the lines go slack once the push exceeds its weight); at initialization at least -1 N (a master's rounding of 0, read as 0: the drawworks starts holding the string); over a step it follows its derivative where the master sets one, else it is extrapolated from the last two values; at most 2e7 N (2000 t) either way, beyond the largest hook ratings (1250 t)" causality="input" variability="continuous" declaredType="Force" unit="N" min="-2e7" max="2e7" start="0.0"/>
    <Float64 name="slips_load" valueReference="1100" description="Load of the string on the slips (the string model's slips_load): with string_in_slips the elevator is latched on the string in the slips, which holds the hook down with hook_load + slips_load; otherwise not used (the block carries only itself while the string is in the slips); down to -1 N is a master's rounding of 0, at most 2e7 N" causality="input" variability="continuous" declaredType="Force" unit="N" min="-1" max="2e7" start="0.0"/>
    <Float64 name="hook_speed_command" valueReference="2" description="The driller's lever: hook speed wanted, positive down (the speed loop turns it into drum speed); at most 10 m/s either way, beyond the fastest blocks (about 2 m/s; the motor power limit caps the speed anyway)" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0.0"/>
    <Float64 name="wob_setpoint" valueReference="3" description="WOB the autodriller holds (control_mode = autodriller), as the surface_wob it infers; 0 to 5e6 N, as the string scenarios' WOB (the heaviest bits take about 5e5 N)" causality="input" variability="continuous" declaredType="Force" unit="N" min="0" max="5e6" start="0.0"/>
    <Float64 name="hook_displacement" valueReference="10" description="Hook (travelling block) displacement, positive down, 0 at the start" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hook_velocity" valueReference="11" description="Hook velocity, positive down" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="fast_line_tension" valueReference="12" description="Tension of the fast line (drum side)" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="dead_line_tension" valueReference="13" description="Tension of the dead line (anchor side)" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="measured_hook_load" valueReference="14" description="Weight-indicator reading: lines x dead-line tension, travelling equipment included" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="drum_speed" valueReference="15" description="Drum speed, positive hoisting" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="motor_torque" valueReference="16" description="Motor torque at the motor shaft, all motors, positive hoisting" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="motor_power" valueReference="17" description="Motor power, positive motoring, negative regenerating" causality="output" variability="continuous" initial="calculated" unit="W"/>
    <Float64 name="line_force" valueReference="18" description="Pull of all lines on the travelling block" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="brake_torque" valueReference="19" description="Brake torque on the drum, positive hoisting" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="surface_wob" valueReference="40" description="WOB inferred at surface: the off-bottom weight-indicator reading (tared before the tag) minus the filtered reading" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="commanded_hook_speed" valueReference="41" description="Hook speed the drive follows: the lever, or the autodriller's command, positive down" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="rig_heave" valueReference="1000" description="Heave of the rig floor: its vertical position relative to the sea floor, positive up (a vessel-motion model or a time series gives it); the crown moves with it, hook_displacement stays relative to the sea floor from its start; within +-30 m (design storms heave some 15 m)" causality="input" variability="continuous" unit="m" min="-30" max="30" start="0.0"/>
    <Float64 name="rig_heave_velocity" valueReference="1001" description="Velocity of the rig floor's heave, positive up: over a step the floor moves from rig_heave at this speed; within +-20 m/s (30 m at a 10 s period moves at 9.4 m/s)" causality="input" variability="continuous" unit="m/s" min="-20" max="20" start="0.0"/>
    <Float64 name="compensator_stroke" valueReference="1010" description="Heave the compensator takes up: passive, the stroke from mid-stroke (positive extended, the hook lower under the block); active, the hook lowered against the rig floor by the drum beyond the driller's path; none, 0" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hook_heave_residual" valueReference="1011" description="The heave the compensator left to the hook, positive up: the rig floor's heave since the start minus compensator_stroke" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="compensated_mass" valueReference="1020" description="Passive compensator: the part of travelling_mass below it (hook, top drive; default 25 t under a 10 t block); 10 kg to 5e5 kg, and below travelling_mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="10" max="500000" start="25000.0"/>
    <Float64 name="compensator_stiffness" valueReference="1021" description="Passive compensator: gas-spring stiffness at mid-stroke, k_c = n p A^2 / V (default 2e4: +-76 kN over the 7.62 m stroke); 10 N/m to 1e8 N/m; the gas column n F/k_c must be at least the stroke" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="10" max="1e8" start="20000.0"/>
    <Float64 name="compensator_stroke_length" valueReference="1022" description="Passive compensator: its full stroke (default 7.62 m = 25 ft); the hook stops at either end; 0.1 m to 20 m" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="20" start="7.62"/>
    <Float64 name="compensator_damping" valueReference="1023" description="Passive compensator: viscous damping (default 1e4: 22 % of critical for 25 t on 2e4 N/m); 0 to 1e7 N.s/m" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1e7" start="10000.0"/>
    <Float64 name="compensator_polytropic_exponent" valueReference="1024" description="Passive compensator: polytropic exponent n of the gas, p V^n constant (1 isothermal, 1.4 adiabatic nitrogen; default 1.3); 1 to 2" causality="parameter" variability="fixed" initial="exact" unit="1" min="1" max="2" start="1.3"/>
    <Float64 name="heave_measurement_lag" valueReference="1025" description="Active compensation: lag of the heave measurement, a pure delay (motion reference unit, filtering; default 0.05 s); 0 to 2 s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="2" start="0.05"/>
    <Float64 name="heave_compensation_bandwidth" valueReference="1026" description="Active compensation: bandwidth of the loop, the hook offset follows the measured heave as 1/(1 + s/bandwidth) (default 10 rad/s); 0.01 to 1000 rad/s" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.01" max="1000" start="10.0"/>
    <Float64 name="sheave_efficiency" valueReference="100" description="Efficiency K of one turning sheave (API RP 9B plain bearings: 0.9615; roller bearings about 0.98); 1 = frictionless; below 0.9 runs with a warning; at least 0.5 (a sheave that loses half the tension is seized)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.5" max="1" start="0.9615"/>
    <Float64 name="travelling_mass" valueReference="101" description="Travelling equipment: block, hook, top drive, links and elevator (workover blocks about 2 t; 350 t land rigs 35 t); 100 kg to 5e5 kg, above 1.5e5 kg runs with a warning" causality="parameter" variability="fixed" initial="exact" unit="kg" min="100" max="500000" start="35000.0"/>
    <Float64 name="drum_radius" valueReference="102" description="Drum radius to the centre of the first wrap layer (drums have 0.3-0.6 m, 20-30 line diameters); 0.1-2 m" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="2" start="0.42"/>
    <Float64 name="line_diameter" valueReference="103" description="Drill-line diameter (1/2 in = 12.7 mm on small rigs to 2-1/4 in = 57 mm offshore); 5-100 mm; it sets the step of the layer radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.005" max="0.1" start="0.034925"/>
    <Float64 name="initial_line_on_drum" valueReference="104" description="Line on the drum at the start (only with wraps_per_layer &gt; 0); at most 1e4 m, and it must fit in half the drum's 40 layers" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="10000" start="0.0"/>
    <Float64 name="drum_inertia" valueReference="105" description="Inertia turning with the drum, motor rotors through the gearbox included (default 8000: drum 1000, two 15 kg.m2 rotors x 15^2); 10 to 1e6 kg.m2 (a six-motor offshore drawworks has about 1e5)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="10" max="1e6" start="8000.0"/>
    <Float64 name="gear_ratio" valueReference="106" description="Gearbox ratio, motor speed / drum speed (1 = direct-drive permanent-magnet drawworks; AC drives 10-40); 1-100" causality="parameter" variability="fixed" initial="exact" unit="1" min="1" max="100" start="15.0"/>
    <Float64 name="motor_torque_limit" valueReference="107" description="Largest motor torque at the motor shaft, all motors (two 750 kW AC motors: 14 kN.m; direct-drive motors some 100 kN.m); 100 N.m to 1e6 N.m" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="100" max="1e6" start="14000.0"/>
    <Float64 name="motor_power_limit" valueReference="108" description="Largest motor power, motoring or regenerating (workover rigs about 200 kW, 2000 hp land rigs 1.5 MW, the largest offshore drawworks 6000-8000 hp, 4.5-6 MW); 1e4 W to 2e7 W, above 1e7 W runs with a warning" causality="parameter" variability="fixed" initial="exact" unit="W" min="10000" max="2e7" start="1500000.0"/>
    <Float64 name="line_stiffness" valueReference="109" description="Stiffness of the drill line seen at the hook, n^2 E_w A_w / line length (default 1e7: 10 lines of 1-3/8 in, 370 m); 1e4 N/m (one 1/2-in line, E_w A_w about 5e6 N, over 500 m) to 1e9 N/m (24 lines of 2-1/4 in, 1.2e8 N, over 100 m)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="10000" max="1e9" start="10000000.0"/>
    <Float64 name="line_damping" valueReference="110" description="Viscous damping of the drill line seen at the hook (default 2.4e4: 2 % of critical, 2 sqrt(k m), for the default block; ropes have 1-3 %); 0 to 1e7 N.s/m, 8 times critical for the defaults" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1e7" start="24000.0"/>
    <Float64 name="speed_gain" valueReference="111" description="Proportional gain of the drum speed loop (drum torque per drum speed error; drum_inertia x the loop bandwidth, default 5 rad/s); 0 to 1e8 (100 rad/s on 1e6 kg.m2)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" max="1e8" start="40000.0"/>
    <Float64 name="speed_integral_gain" valueReference="112" description="Integral gain of the drum speed loop (drum torque per radian of drum angle error; speed_gain x bandwidth / 4); 0 to 1e10 (2.5e9 for the largest speed_gain at 100 rad/s)" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" min="0" max="1e10" start="50000.0"/>
    <Float64 name="brake_holding_torque" valueReference="113" description="Holding torque of the brake at the drum (default 4e5: twice the drum torque of the rated 350 t on 10 lines); 1e3 N.m to 1e7 N.m, ten times the 8e5 N.m that 1250 t on 12 lines needs at a 0.8 m drum radius" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="1000" max="1e7" start="400000.0"/>
    <Float64 name="sheave_friction_travel" valueReference="114" description="Fast-line travel over which the sheave friction turns over when the line reverses (default 5 cm: a few degrees of sheave rotation); 0.1 mm to 10 m (two turns of a 1.5 m sheave)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-4" max="10" start="0.05"/>
    <Float64 name="max_substep" valueReference="115" description="Largest internal time step; the model also stays below a tenth of the inverse of its fastest rate (block on line, damping, speed loop); at least 1e-6 s, and a communication step needing more than 1e8 sub-steps (a few seconds of computing) is refused, so no fmi2DoStep runs unbounded" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="rop_limit" valueReference="120" description="Autodriller: fastest pay-out, the ROP limit (default 60 m/h); 1e-5 m/s (0.036 m/h) to 0.1 m/s (360 m/h, beyond the fastest drilling, about 150 m/h)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-5" max="0.1" start="0.016666666666666666"/>
    <Float64 name="wob_p_gain" valueReference="121" description="Autodriller: hook speed per newton of WOB error (default 2.5e-7); at most 1e-5, so that even a short stiff string (1e7 N/m) answers in 1/(k K_p) &gt;= 10 ms, slower than the drawworks' speed loop" causality="parameter" variability="fixed" initial="exact" unit="m/(s.N)" min="0" max="1e-5" start="2.5e-7"/>
    <Float64 name="wob_i_gain" valueReference="122" description="Autodriller: integral gain, hook speed per newton-second of WOB error (default wob_p_gain / 40 s); at most 1e-5, the largest wob_p_gain with its integral corner at 1 s" causality="parameter" variability="fixed" initial="exact" unit="m/(s2.N)" min="0" max="1e-5" start="6.25e-9"/>
    <Float64 name="tag_threshold" valueReference="123" description="Drop of the filtered weight-indicator reading below the tare that counts as the tag (default 20 kN, above the ringing of the hook load); 100 N to 1e6 N (100 t)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" unit="N" min="100" max="1e6" start="20000.0"/>
    <Float64 name="hook_load_filter_time" valueReference="124" description="Time constant of the filter on the weight-indicator reading (default 1 s, as a driller's WOB display); 1 ms to 100 s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" max="100" start="1.0"/>
    <Float64 name="tare_delay" valueReference="125" description="Off bottom the tare is the filtered reading of tare_delay to 2 tare_delay ago (default 10 s); 0.1 s to 3600 s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.1" max="3600" start="10.0"/>
    <Int32 name="lines" valueReference="200" description="Lines strung between crown and travelling block (8-12 on land rigs, 12-16 offshore); 1-24, above 16 runs with a warning" causality="parameter" variability="fixed" initial="exact" min="1" max="24" start="10"/>
    <Int32 name="wraps_per_layer" valueReference="201" description="Wraps per layer on the drum (a 1.5 m drum holds 42 of 1-3/8 in line); 0 keeps the drum radius constant; at most 200 (a 2 m drum of 1/2-in line has 160)" causality="parameter" variability="fixed" initial="exact" min="0" max="200" start="0"/>
    <Enumeration name="control_mode" valueReference="202" description="Who sets the hook speed: the lever or the autodriller" causality="parameter" variability="fixed" initial="exact" declaredType="ControlMode" min="1" max="2" start="1"/>
    <Int32 name="control_mode_index" valueReference="210" description="control_mode as an Integer (1 speed_command, 2 autodriller), for importers without Enumerations (OSP libcosim); one value with control_mode" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Enumeration name="heave_compensation" valueReference="1050" description="Heave compensation of a floating rig: none, passive (gas spring) or active (drum)" causality="parameter" variability="fixed" initial="exact" declaredType="HeaveCompensation" min="1" max="3" start="1"/>
    <Int32 name="heave_compensation_index" valueReference="1051" description="heave_compensation as an Integer (1 none, 2 passive, 3 active), for importers without Enumerations (OSP libcosim); one value with heave_compensation" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Boolean name="brake_engaged" valueReference="300" description="Brake set (the drive is off and its integral holds the load torque)" causality="input" variability="discrete" start="true"/>
    <Boolean name="string_in_slips" valueReference="301" description="The string sits in the slips, latched in the elevator: the hook rises only once the lines lift the whole hook_load + slips_load" causality="input" variability="discrete" start="false"/>
    <Boolean name="tagged" valueReference="310" description="The WOB display has seen the bit tag bottom (the tare is held)" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="1010" dependencies=""/>
    <Output valueReference="1011" dependencies=""/>
    <Output valueReference="310" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="1010"/>
    <InitialUnknown valueReference="1011"/>
    <InitialUnknown valueReference="310" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
