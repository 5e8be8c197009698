<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DynamicTorqueDrag" guid="{f947d668-1d03-8e30-8b55-a5c8556f908f}"
  description="Dynamic torque and drag of a drill string: hook displacement, WOB, top-drive speed and torque on bit in; hook load and surface torque out"
  generationTool="dynamic_torque_drag 0.1.0" version="0.1.0"
  variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DynamicTorqueDrag" needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true"
    maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="ft" factor="3.280839895"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="m/h" factor="3600"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="bar" factor="1e-5"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa.s"><BaseUnit kg="1" m="-1" s="-1"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="N.s/m2"><BaseUnit kg="1" m="-1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="rpm" factor="9.549296585513721"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/><DisplayUnit name="kN.m" factor="0.001"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/rad"><BaseUnit kg="1" m="1" s="-1" rad="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Force"><Real quantity="Force" unit="N" displayUnit="kN"/></SimpleType>
    <SimpleType name="Angle"><Real quantity="Angle" unit="rad" displayUnit="deg"/></SimpleType>
    <SimpleType name="Pressure"><Real quantity="Pressure" unit="Pa" displayUnit="bar"/></SimpleType>
    <SimpleType name="RateOfPenetration"><Real quantity="Velocity" unit="m/s" displayUnit="m/h"/></SimpleType>
    <SimpleType name="AngularVelocity"><Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/></SimpleType>
    <SimpleType name="Torque"><Real quantity="Torque" unit="N.m" displayUnit="kN.m"/></SimpleType>
    <SimpleType name="FrictionModel"><Enumeration>
      <Item name="static" value="1" description="Static soft string (Johancsik)"/>
      <Item name="rigid" value="2" description="Rigid dynamic string (Miska)"/>
      <Item name="elastic_constant" value="3" description="Elastic string, constant friction direction"/>
      <Item name="elastic_karnopp" value="4" description="Elastic string, Karnopp friction (the paper's model)"/>
    </Enumeration></SimpleType>
    <SimpleType name="InitialFriction"><Enumeration>
      <Item name="none" value="1" description="No friction at rest"/>
      <Item name="pick_up" value="2" description="Friction mobilised against upward motion"/>
      <Item name="slack_off" value="3" description="Friction mobilised against downward motion"/>
    </Enumeration></SimpleType>
    <SimpleType name="TopDriveModel"><Enumeration>
      <Item name="kinematic" value="1" description="The top of the string turns at top_drive_speed, whatever the torque"/>
      <Item name="speed_controlled" value="2" description="Top-drive inertia with a PI speed loop towards top_drive_speed and a torque limit"/>
    </Enumeration></SimpleType>
    <SimpleType name="BitModel"><Enumeration>
      <Item name="prescribed" value="1" description="The WOB is the wob input (negative: a pull on a stuck bit)"/>
      <Item name="on_bottom" value="2" description="The bit meets the hole bottom through the contact law; the WOB is an output and the bottom deepens at the drilling law's ROP"/>
    </Enumeration></SimpleType>
    <SimpleType name="Breakaway"><Enumeration>
      <Item name="karnopp" value="1" description="A node breaking free slides at mu_d N at once (Karnopp, Eq. 7)"/>
      <Item name="static_in_band" value="2" description="A node breaking free keeps mu_s N until it leaves the band (Aarsnes &amp; Shor 2018); with a band of finite width the friction is velocity-weakening and strings stick and slip"/>
    </Enumeration></SimpleType>
    <SimpleType name="NormalForce"><Enumeration>
      <Item name="soft_string" value="1" description="Eq. 4: tension x curvature, weight and the centripetal term"/>
      <Item name="weight_only" value="2" description="The weight component normal to the pipe, q g sin(inclination), as Aarsnes &amp; Shor 2018"/>
    </Enumeration></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="hook_displacement" valueReference="1" causality="input" variability="continuous" description="Hook displacement, positive down (into the hole), 0 at the start; within 20 000 m either way, the deepest supported well">
      <Real unit="m" min="-20000" max="20000" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wob" valueReference="2" causality="input" variability="continuous" description="Weight on bit (0 = off bottom, negative = pull on a stuck bit); the bit force is -wob; within 5 MN either way, beyond the weight of any string and the pull that parts 5-in S-135 pipe (3.1 MN)">
      <Real declaredType="Force" unit="N" min="-5e6" max="5e6" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="top_drive_speed" valueReference="3" causality="input" variability="continuous" description="Top-drive speed, positive clockwise seen from above: the speed of the top of the string (top_drive_model = kinematic) or the speed set point (speed_controlled); within 104.7 rad/s (1000 rpm) either way, four times the fastest top drives">
      <Real declaredType="AngularVelocity" unit="rad/s" min="-104.71975511965977" max="104.71975511965977" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_on_bit" valueReference="4" causality="input" variability="continuous" description="Torque on bit, positive when it resists the drilling rotation (0 = off bottom); within 1e6 N.m either way, twenty times what bits take (some 50 kN.m)">
      <Real declaredType="Torque" unit="N.m" min="-1e6" max="1e6" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hook_velocity" valueReference="5" causality="input" variability="continuous" description="Hook velocity, positive down, as the drawworks computes it (used when use_hook_velocity is set); within 10 m/s either way, beyond any drawworks (the fastest blocks travel about 2 m/s)">
      <Real unit="m/s" min="-10" max="10" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hook_load" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Hook load: real axial force the hook exerts on the string, upward positive">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="bit_displacement" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Bit displacement since the start, positive down">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bit_velocity" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Bit velocity, positive down">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="stick_fraction" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Fraction of the nodes in wall contact (the hook node and contact-free nodes left out) that stick; 0 when no node touches the wall">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="min_effective_force" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Smallest effective axial force along the string (negative = compression)">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="max_effective_force" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Largest effective axial force along the string">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="string_stretch" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Change of the string's length since the start (bit minus hook displacement)">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="standpipe_pressure" valueReference="17" causality="output" variability="continuous" initial="calculated" description="Gauge pressure inside the pipe at the top of the string (surface lines not included)">
      <Real declaredType="Pressure" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="bottom_hole_pressure" valueReference="18" causality="output" variability="continuous" initial="calculated" description="Gauge pressure in the annulus at the bit">
      <Real declaredType="Pressure" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="bit_pressure_drop" valueReference="19" causality="output" variability="continuous" initial="calculated" description="Pressure drop across the bit nozzles">
      <Real declaredType="Pressure" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pump_open_force" valueReference="20" causality="output" variability="continuous" initial="calculated" description="Net downward force of the bit's pressure drop and jet on the string">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="surge_pressure" valueReference="1000" causality="output" variability="continuous" initial="calculated" description="Surge pressure at the bit: the bottom-hole pressure change the pipe's motion makes (+ surge running in, - swab pulling out), from each segment's displaced flow and the mud's clinging (docs/surge.md); included in bottom_hole_pressure">
      <Real declaredType="Pressure" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="ecd_bit" valueReference="1001" causality="output" variability="continuous" initial="calculated" description="Equivalent circulating density at the bit: annular pressure (back pressure, hydrostatic, friction, surge) over g TVD; 0 without mud">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="ecd_shoe" valueReference="1002" causality="output" variability="continuous" initial="calculated" description="Equivalent circulating density at the casing shoe (shoe_depth); 0 without a shoe or without mud">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="surface_torque" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Surface torque: the torque the top drive exerts on the string">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="bit_rotary_speed" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Rotary speed of the bit">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="string_twist" valueReference="32" causality="output" variability="continuous" initial="calculated" description="Twist of the string: top angle minus bit angle">
      <Real declaredType="Angle" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="surface_rotary_speed" valueReference="33" causality="output" variability="continuous" initial="calculated" description="Rotary speed of the top drive's quill (the top of the string)">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="top_drive_torque" valueReference="34" causality="output" variability="continuous" initial="calculated" description="Motor torque of the top drive (kinematic: equal to surface_torque)">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="max_torque" valueReference="35" causality="output" variability="continuous" initial="calculated" description="Largest torque along the string">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="stick_slip_severity" valueReference="36" causality="output" variability="continuous" initial="calculated" description="Stick-slip severity of the bit over the last severity_window seconds, (max - min) / (2 mean) of bit_rotary_speed as drilling logs report it: above 1 the bit stops (full stick-slip); 0 while it does not turn">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="bit_stick_fraction" valueReference="37" causality="output" variability="continuous" initial="calculated" description="Share of the last severity_window seconds the bit stood still">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="buckling_margin_min" valueReference="40" causality="output" variability="continuous" initial="calculated" description="Smallest buckling margin along the string: sinusoidal critical load minus compressive effective force (negative = buckled there)">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="buckling_margin_md" valueReference="41" causality="output" variability="continuous" initial="calculated" description="Measured depth of the smallest buckling margin: where the string buckles first">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_utilisation" valueReference="42" causality="output" variability="continuous" initial="calculated" description="Largest von Mises stress (tension, bending in curved hole, torque, pressures) over yield_strength along the string">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_utilisation_md" valueReference="43" causality="output" variability="continuous" initial="calculated" description="Measured depth of max_utilisation">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wob_downhole" valueReference="50" causality="output" variability="continuous" initial="calculated" description="Weight on bit at the bit: the contact law's (bit_model = on_bottom) or the wob input (prescribed)">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rop" valueReference="51" causality="output" variability="continuous" initial="calculated" description="Rate of penetration: how fast the hole bottom deepens, from the drilling law (on_bottom); 0 with a prescribed WOB">
      <Real declaredType="RateOfPenetration" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="hole_depth" valueReference="52" causality="output" variability="continuous" initial="calculated" description="Depth (MD) of the hole bottom (on_bottom); prescribed: the bit's starting depth">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="bit_torque" valueReference="53" causality="output" variability="continuous" initial="calculated" description="Torque on bit: the bit-torque law mu_b WOB D_bit / 3 while the bit turns on bottom (on_bottom), else the torque_on_bit input (prescribed)">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mu_static" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Maximum sticking friction factor (Karnopp), at least mu_dynamic; above 1 runs with a warning">
      <Real unit="1" min="0" max="2" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="mu_dynamic" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Sliding friction factor; above 1 runs with a warning (at 2 a 90 deg build already multiplies the tension by exp(2 pi/2) = 23)">
      <Real unit="1" min="0" max="2" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="karnopp_velocity" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Karnopp velocity band: |v| below it counts as at rest; above 0.01 m/s, the slowest real motion (ROP 36 m/h), runs with a warning (slow sliding then counts as sticking, as in the wide stick bands of torsional stick-slip studies); at most 1 m/s, a trip's speed">
      <Real unit="m/s" min="1e-8" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="karnopp_angular_velocity" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Band on the angular speed while the string turns (Aarsnes &amp; Shor's omega_c, 1.5 rad/s in their cases): a node counts as at rest when its slip speed is below this times its contact radius; 0 (default) = karnopp_velocity; at most 10 rad/s (95 rpm)">
      <Real declaredType="AngularVelocity" unit="rad/s" min="0" max="10" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="shoe_depth" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Casing shoe (MD): cased-hole friction factors above, open-hole below; 0 = no casing, mu_static and mu_dynamic everywhere">
      <Real unit="m" min="0" max="20000" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mu_cased" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Sliding friction factor in cased hole (above shoe_depth)">
      <Real unit="1" min="0" max="2" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="mu_open" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Sliding friction factor in open hole (below shoe_depth)">
      <Real unit="1" min="0" max="2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="mu_cased_static" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Maximum sticking friction factor in cased hole (above shoe_depth)">
      <Real unit="1" min="0" max="2" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="mu_open_static" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Maximum sticking friction factor in open hole (below shoe_depth)">
      <Real unit="1" min="0" max="2" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="kop_depth" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Kick-off depth (MD) of the built-in profile; the build must end above total_depth">
      <Real unit="m" min="0" max="20000" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="build_radius" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Radius of the build section of the built-in profile (10 m: the tightest short-radius wells); at least 10 segment lengths, see segment_length">
      <Real unit="m" min="10" max="100000" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="final_inclination" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Inclination after the build of the built-in profile">
      <Real declaredType="Angle" unit="rad" min="0" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="azimuth" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Azimuth of the built-in profile">
      <Real declaredType="Angle" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="total_depth" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Total depth (MD) of the hole of the built-in profile (it may end inside the build; 20 km: beyond the longest wells, about 15 km MD)">
      <Real unit="m" min="10" max="20000" start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="bit_depth" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Bit depth (MD along the well path): the string hangs from the surface to here; 0 = at the well's total depth">
      <Real unit="m" min="0" max="20000" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pipe_od" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Pipe outer diameter (one-section string); below hole_diameter">
      <Real unit="m" min="0.01" max="1" start="0.127"/>
    </ScalarVariable>
    <ScalarVariable name="pipe_id" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Pipe inner diameter (one-section string); below pipe_od">
      <Real unit="m" min="0" max="1" start="0.1086104"/>
    </ScalarVariable>
    <ScalarVariable name="pipe_linear_mass" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Pipe mass per length in air, tool joints included (3/4-inch coiled tubing about 0.5, 11-inch collars about 450); over the steel area it must give 1000-20000 kg/m3">
      <Real unit="kg/m" min="0.1" max="1000" start="29.05"/>
    </ScalarVariable>
    <ScalarVariable name="young_modulus" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Young's modulus of the pipe (composite about 2e10, steel 2.07e11)">
      <Real declaredType="Pressure" unit="Pa" min="1e10" max="4e11" start="207000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="poisson_ratio" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Poisson ratio of the pipe (below 0.5, the incompressible limit)">
      <Real unit="1" min="0" max="0.49" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="yield_strength" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="Minimum yield strength of the pipe grade (default G-105, 724 MPa; API grades E-75 to V-150 span 517-1034 MPa); from 1e8 Pa, a third of aluminium drill pipe's 300 MPa, the weakest pipe made, to 2e9 Pa, the strongest (maraging) steels">
      <Real declaredType="Pressure" unit="Pa" min="1e8" max="2e9" start="723949485.0"/>
    </ScalarVariable>
    <ScalarVariable name="stand_length" valueReference="1102" causality="parameter" variability="fixed" initial="exact" description="Length of one stand: what a change of stands_removed takes off or adds at the top of the string; from a single range-1 joint (about 5.5 m) to three range-3 joints (about 45 m)">
      <Real unit="m" min="1" max="50" start="28.0"/>
    </ScalarVariable>
    <ScalarVariable name="slips_load" valueReference="1103" causality="output" variability="continuous" initial="calculated" description="Load of the string on the slips while in_slips: the real axial force at its top, which the hook carries otherwise (hook_load is 0 in the slips); 0 on the hook">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="bit_measured_depth" valueReference="1104" causality="output" variability="continuous" initial="calculated" description="Measured depth of the bit now: where it started (the parameter bit_depth, or the well's total depth) plus its displacement since then; a connection does not move it">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="top_displacement" valueReference="1105" causality="output" variability="continuous" initial="calculated" description="Position of the string's top in the hook's frame (+ down, 0 where hook_displacement started): in the slips where they hold it; the hook meets the string's top there before in_slips turns false">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="steel_density" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Steel density: the string displaces pipe_linear_mass / steel_density of mud per length, tool joints included (buoyancy)">
      <Real unit="kg/m3" min="1000" max="20000" start="7850.0"/>
    </ScalarVariable>
    <ScalarVariable name="shear_modulus" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="Shear modulus of the pipe; 0 = young_modulus / (2 (1 + poisson_ratio)) (steel 7.96e10); otherwise 1e9 to 2e11 Pa: isotropic pipe has E/3 to E/2, so 3.3e9 for the softest young_modulus to 2e11 for the stiffest, composite pipe down to about E/10">
      <Real declaredType="Pressure" unit="Pa" min="0" max="2e11" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_radius" valueReference="128" causality="parameter" variability="fixed" initial="exact" description="Radius at which the pipe touches the wall (tool-joint OD / 2 where joints touch, 0.084 m for 5-in pipe's 6-5/8-in joints); 0 = pipe_od / 2; at most 0.5 m, half the largest pipe_od">
      <Real unit="m" min="0" max="0.5" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="hole_diameter" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="Hole diameter (annulus; also the clearance of the buckling check, with or without mud); above every pipe OD">
      <Real unit="m" min="0.05" max="2" start="0.21589999999999998"/>
    </ScalarVariable>
    <ScalarVariable name="mud_density" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Mud density; above steel (7850 kg/m3) runs with a warning">
      <Real unit="kg/m3" min="1" max="20000" start="1100.0"/>
    </ScalarVariable>
    <ScalarVariable name="plastic_viscosity" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="Bingham plastic viscosity PV (water 1e-3)">
      <Real unit="Pa.s" min="1e-4" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="yield_point" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="Bingham yield point YP (drilling muds up to about 25 Pa)">
      <Real declaredType="Pressure" unit="Pa" min="0" max="100" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="pump_rate" valueReference="134" causality="input" variability="continuous" description="Pump rate (down the pipe, up the annulus); held over each step, the flow steady at once; 0.2 m3/s = 3200 gal/min, beyond the largest rig pumps">
      <Real unit="m3/s" min="0" max="0.2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="annulus_back_pressure" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="Annular pressure at surface (gauge): not below vacuum (-1 atm), at most 1000 bar (a 15 000 psi BOP)">
      <Real declaredType="Pressure" unit="Pa" min="-101325" max="1e8" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pipe_drag_coefficient" valueReference="136" causality="parameter" variability="fixed" initial="exact" description="Viscous mud drag on the moving pipe per length and velocity (0 = paper's model; about 1e3 damps the paper's vertical section critically); drag x max_time_step must stay below the linear mass, or one step would reverse a velocity">
      <Real unit="N.s/m2" min="0" max="10000" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="mud_damping_scale" valueReference="138" causality="parameter" variability="fixed" initial="exact" description="Scale of the laminar Couette drag of the mud (plastic viscosity) on the moving and turning pipe, on with the fluid: 1 = the formula (2 pi PV / ln(r_h/r_p) axially, 4 pi PV r_p2 r_h2 / (r_h2 - r_p2) in rotation; 0.24 N.s/m2 and 1.6e-3 N.m.s/rad per m for 5-in pipe in an 8.5-in hole at 20 cP), 0 = none; at most 1000">
      <Real unit="1" min="0" max="1000" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="bit_nozzle_area" valueReference="137" causality="parameter" variability="fixed" initial="exact" description="Total flow area of the bit nozzles (0 = no bit pressure drop; bits have 2e-4 to 1.5e-3 m2, 0.3-2.3 in2); otherwise at least 2e-5 m2 (one 7/32-in nozzle, the smallest made) and at most 5e-3 m2 (six 1-1/4-in nozzles, beyond the largest bits)">
      <Real unit="m2" min="0" max="0.005" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fann_600" valueReference="1003" causality="parameter" variability="fixed" initial="exact" description="Fann 35 dial reading at 600 rpm of the mud report; &gt; 0: the mud (the pumps' friction losses and the surge) is the API RP 13D Herschel-Bulkley fluid of fann_600, fann_300, fann_6, fann_3 (power law with fann_6 = fann_3 = 0); 0 = the Bingham plastic of plastic_viscosity and yield_point; the dial reads 0-300">
      <Real unit="1" min="0" max="300" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fann_300" valueReference="1004" causality="parameter" variability="fixed" initial="exact" description="Fann 35 dial reading at 300 rpm (below fann_600; used when fann_600 &gt; 0)">
      <Real unit="1" min="0" max="300" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fann_6" valueReference="1005" causality="parameter" variability="fixed" initial="exact" description="Fann 35 dial reading at 6 rpm (between fann_3 and 2 fann_3: the yield stress 2 fann_3 - fann_6 is not negative)">
      <Real unit="1" min="0" max="300" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fann_3" valueReference="1006" causality="parameter" variability="fixed" initial="exact" description="Fann 35 dial reading at 3 rpm">
      <Real unit="1" min="0" max="300" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="top_drive_inertia" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Rotating inertia of the top drive at the quill (speed_controlled): motor rotors of 10-30 kg.m2 through gearboxes of 8-10 give 500-3000 kg.m2; at most 1e4, three times the largest; 0 = the top node alone">
      <Real unit="kg.m2" min="0" max="10000" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_loop_p_gain" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Proportional gain of the top drive's speed loop, in impedance units: the pipe's torsional impedance J_p sqrt(G rho) is about 300 N.m.s/rad for 5-in pipe, 700 for 6-5/8-in; soft-torque drives match it, stiff drives use 30-100 times it (default 3e4); at most 1e6, over 1000 times the largest pipe's, where a drive is kinematic (the P term is implicit, so any gain is stable)">
      <Real unit="N.m.s/rad" min="0" max="1e6" start="30000.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_loop_i_gain" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="Integral gain of the top drive's speed loop: speed_loop_p_gain times the integral corner frequency, 0.5-2 rad/s in drives (default 1 rad/s); at most 1e7, a 10 rad/s corner on the largest proportional gain">
      <Real unit="N.m/rad" min="0" max="1e7" start="30000.0"/>
    </ScalarVariable>
    <ScalarVariable name="top_drive_torque_limit" valueReference="153" causality="parameter" variability="fixed" initial="exact" description="Largest motor torque of the top drive (speed_controlled): top drives deliver 30-150 kN.m (250 kN.m to make up joints); 100 N.m (turns no string) to 1e6 N.m (no limit in practice)">
      <Real declaredType="Torque" unit="N.m" min="100" max="1e6" start="60000.0"/>
    </ScalarVariable>
    <ScalarVariable name="torsional_damping" valueReference="154" causality="parameter" variability="fixed" initial="exact" description="Viscous moment of the mud on the turning pipe per metre of string and rad/s (0 = none): laminar Couette flow of a 20 cP mud between 5-in pipe and an 8.5-in hole gives 1.6e-3; at most 100, and torsional_damping x max_time_step must stay below the pipe's polar inertia per length (0.093 kg.m2/m for 5-in pipe), or one step would reverse a rotation">
      <Real unit="N.s/rad" min="0" max="100" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torsional_damping_rate" valueReference="157" causality="parameter" variability="fixed" initial="exact" description="Viscous damping of the rotation in proportion to the pipe's polar inertia: moment -k_t rho J omega per length (Aarsnes &amp; Shor's k_t as a rate; their code's well B applies 0.083/s); 0 = none; at most 100/s, and its product with max_time_step must stay below 1">
      <Real unit="1/s" min="0" max="100" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="severity_window" valueReference="158" causality="parameter" variability="fixed" initial="exact" description="Moving window of stick_slip_severity and bit_stick_fraction (drilling logs use 5-30 s, a few stick-slip periods); from 0.01 s to 600 s">
      <Real unit="s" min="0.01" max="600" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_damping" valueReference="155" causality="parameter" variability="fixed" initial="exact" description="Retardation time eta of the torsional strain rate (Kelvin-Voigt): torque G J (dtheta/ds + eta domega/ds); it damps a torsional wave of angular frequency W by the ratio eta W / 2, so the mesh's shortest waves most (see docs/rotation.md); 0 = none; at most 1e-2 s">
      <Real unit="s" min="0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="set_point_filter_time" valueReference="156" causality="parameter" variability="fixed" initial="exact" description="Time constant of a first-order filter on the speed loop's set point (speed_controlled; Aarsnes &amp; Shor 2018 use 1 s); 0 = none; at most 100 s">
      <Real unit="s" min="0" max="100" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bottom_offset" valueReference="160" causality="parameter" variability="fixed" initial="exact" description="Hole bottom below the bit at the start (bit_model = on_bottom; 0 = on bottom); at most 100 m, three stands: a bit further off bottom is tripping, not drilling">
      <Real unit="m" min="0" max="100" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bit_diameter" valueReference="161" causality="parameter" variability="fixed" initial="exact" description="Bit diameter D_bit of the drilling and torque laws (8.5 in default); from slim-hole bits (3 7/8 in, 0.098 m) to 36-in spud bits (0.91 m)">
      <Real unit="m" min="0.05" max="1" start="0.21589999999999998"/>
    </ScalarVariable>
    <ScalarVariable name="contact_stiffness" valueReference="162" causality="parameter" variability="fixed" initial="exact" description="Stiffness k of the rock under the bit (one-sided penalty contact, WOB = k penetration + c rate); 1e8 = 1 mm per 100 kN; from 1e5 (1 m per 100 kN, softer than any formation) to 1e11 (four times the bit body's own EA/L, about 2.5e10); the explicit scheme may refuse less, naming the largest stable k">
      <Real unit="N/m" min="100000" max="1e11" start="100000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_damping" valueReference="163" causality="parameter" variability="fixed" initial="exact" description="Damping c of the bit-rock contact, on the rate of penetration (1e5: close to the pipe's impedance 1.4e5, so a tag hardly reflects); at most 1e7, 70 times that impedance, beyond which the damper glues the bit to the rock">
      <Real unit="N.s/m" min="0" max="1e7" start="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="specific_energy" valueReference="164" causality="parameter" variability="fixed" initial="exact" description="Intrinsic specific energy eps of the rock (Detournay, Richard &amp; Shepherd 2008 drilling law: depth of cut per revolution (WOB - wob_threshold) / (cutting_ratio eps D_bit/2)); 175 MPa = soft formation, 35.7 m/h at 100 kN and 150 rpm; hard formation 400 MPa; from 1 MPa (clay) to 2 GPa (three times the strongest rock's compressive strength)">
      <Real declaredType="Pressure" unit="Pa" min="1e6" max="2e9" start="175000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wob_threshold" valueReference="165" causality="parameter" variability="fixed" initial="exact" description="WOB W* that saturates the contact of the cutters' wear flats; below it the bit does not cut (soft formation 40 kN, hard 60 kN); at most 1000 kN, above any bit's rated WOB (a 26-in bit takes about 450 kN)">
      <Real declaredType="Force" unit="N" min="0" max="1e6" start="40000.0"/>
    </ScalarVariable>
    <ScalarVariable name="cutting_ratio" valueReference="166" causality="parameter" variability="fixed" initial="exact" description="Cutter force-inclination ratio zeta = tan(back rake + interface friction angle) of the drilling law (0.5-1 measured); 0.1-5 spans angles of 6-79 deg">
      <Real unit="1" min="0.1" max="5" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="bit_friction" valueReference="167" causality="parameter" variability="fixed" initial="exact" description="Bit-specific coefficient of sliding friction mu_b of the torque law TOB = mu_b WOB D_bit / 3 (Pessier &amp; Fear, SPE 24584, 1992: roller cones about 0.2, PDC bits 0.5-1.5)">
      <Real unit="1" min="0" max="2" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="motor_speed" valueReference="168" causality="parameter" variability="fixed" initial="exact" description="Speed of the downhole mud motor relative to the string, added to the string's speed at the bit (150 rpm: a positive-displacement motor at its drilling flow; 0 = no motor); at most 150 rad/s (1430 rpm), beyond turbodrills' 500-1000 rpm">
      <Real declaredType="AngularVelocity" unit="rad/s" min="0" max="150" start="15.707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="oscillator_force" valueReference="169" causality="parameter" variability="fixed" initial="exact" description="Amplitude of an oscillating axial force at the bit (an agitator's pressure pulses on the pump-open area; no shock tool), pushing the string's bottom down by oscillator_force sin(2 pi oscillator_frequency t), on bottom only (0 = none); pulses of 2-5 MPa on 0.01-0.02 m2 give 20-100 kN; at most 1000 kN, as wob_threshold">
      <Real declaredType="Force" unit="N" min="0" max="1e6" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="oscillator_frequency" valueReference="170" causality="parameter" variability="fixed" initial="exact" description="Frequency of the oscillating force at the bit (agitators 5-25 Hz at drilling flow; the paper's vibrating WOB 1-2 Hz); 0.01-100 Hz: above, the 9 m grid (highest axial mode about 180 Hz) no longer resolves it">
      <Real unit="Hz" min="0.01" max="100" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="segment_length" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Largest segment length ds, at most a tenth of the well's smallest radius of curvature (a segment turns &lt;= 0.1 rad: its chord is within 0.05 % of the arc) and of the string length (&gt;= 10 segments: the fundamental axial period within 0.1 %)">
      <Real unit="m" min="0.1" max="100" start="9.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_time_step" valueReference="141" causality="parameter" variability="fixed" initial="exact" description="Largest internal time step, at most the CFL limit segment_length / wave speed; at least 1e-6 s (200 times finer than the paper's 2e-4 s), and a communication step needing more than 1e9 node updates (several seconds of computing) is refused, so no fmi2DoStep runs unbounded">
      <Real unit="s" min="1e-6" max="0.1" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="friction_model" valueReference="200" causality="parameter" variability="fixed" initial="exact" description="Which model runs">
      <Enumeration declaredType="FrictionModel" min="1" max="4" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="initial_friction" valueReference="201" causality="parameter" variability="fixed" initial="exact" description="Friction state of the string at rest at the start">
      <Enumeration declaredType="InitialFriction" min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="top_drive_model" valueReference="202" causality="parameter" variability="fixed" initial="exact" description="How the top of the string turns">
      <Enumeration declaredType="TopDriveModel" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bit_model" valueReference="203" causality="parameter" variability="fixed" initial="exact" description="How the WOB arises: the wob input, or the bit on the hole bottom (contact, drilling and bit-torque laws; needs an elastic friction_model)">
      <Enumeration declaredType="BitModel" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="breakaway" valueReference="204" causality="parameter" variability="fixed" initial="exact" description="Friction of a node breaking free inside the Karnopp band">
      <Enumeration declaredType="Breakaway" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="normal_force" valueReference="205" causality="parameter" variability="fixed" initial="exact" description="Normal force of the wall friction">
      <Enumeration declaredType="NormalForce" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="friction_model_index" valueReference="210" causality="parameter" variability="fixed" initial="exact" description="friction_model as an Integer (1 static, 2 rigid, 3 elastic_constant, 4 elastic_karnopp), for importers without Enumerations (OSP libcosim); one value with friction_model">
      <Integer min="1" max="4" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="initial_friction_index" valueReference="211" causality="parameter" variability="fixed" initial="exact" description="initial_friction as an Integer (1 none, 2 pick_up, 3 slack_off), for importers without Enumerations (OSP libcosim); one value with initial_friction">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="top_drive_model_index" valueReference="212" causality="parameter" variability="fixed" initial="exact" description="top_drive_model as an Integer (1 kinematic, 2 speed_controlled), for importers without Enumerations (OSP libcosim); one value with top_drive_model">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bit_model_index" valueReference="213" causality="parameter" variability="fixed" initial="exact" description="bit_model as an Integer (1 prescribed, 2 on_bottom), for importers without Enumerations (OSP libcosim); one value with bit_model">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="breakaway_index" valueReference="214" causality="parameter" variability="fixed" initial="exact" description="breakaway as an Integer (1 karnopp, 2 static_in_band), for importers without Enumerations (OSP libcosim); one value with breakaway">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="normal_force_index" valueReference="215" causality="parameter" variability="fixed" initial="exact" description="normal_force as an Integer (1 soft_string, 2 weight_only), for importers without Enumerations (OSP libcosim); one value with normal_force">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="stands_removed" valueReference="1101" causality="input" variability="discrete" description="Stands of stand_length taken off the top of the string since the start (negative: added); may change only while in_slips; the string loses or gains the pipe at its top at the next step, its state carried over (docs/rig.md)">
      <Integer min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid_enabled" valueReference="300" causality="parameter" variability="fixed" initial="exact" description="String in mud (buoyancy, pressures); false = in air">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="float_valve" valueReference="1007" causality="parameter" variability="fixed" initial="exact" description="A float valve closes the string's lower end: the moving pipe sends all the mud it displaces up the annulus; false = open end, the displaced mud splits between bore and annulus with equal pressure drops while the pumps are off">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="helically_buckled" valueReference="310" causality="output" variability="discrete" initial="calculated" description="Whether any node is helically buckled: soft-string results are not trustworthy beyond helical buckling">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="on_bottom" valueReference="311" causality="output" variability="discrete" initial="calculated" description="Whether the bit is on bottom: pushes on the rock (on_bottom), or a prescribed WOB above 0; false while the bit hangs free (the tag is its change to true)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="in_slips" valueReference="1100" causality="input" variability="discrete" description="The slips hold the string's top at rest where it is: hook_load is 0 and slips_load carries the string, the hook inputs are not followed; turning false, the hook takes the string's top where the hook is then (docs/rig.md)">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="use_hook_velocity" valueReference="301" causality="parameter" variability="fixed" initial="exact" description="The master passes hook_velocity: over a step the hook moves from where it is to hook_displacement + hook_velocity x step (no lag, no jump); false = it moves to hook_displacement">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="automatic_time_step" valueReference="302" causality="parameter" variability="fixed" initial="exact" description="The model chooses the internal time step in place of max_time_step: 0.9 x the CFL limit, and on bottom no more than the bit contact's stability limit (8x fewer steps than 2e-4 s in the paper's case; stable hook loads within 0.15 %, see docs/speed.md); false = max_time_step">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="survey_file" valueReference="400" causality="parameter" variability="fixed" initial="exact" description="Survey: CSV (md, inclination, azimuth in m, deg, deg) or WITSML 1.4.1/2.0 trajectory XML (values in their uom); empty = the built-in profile; relative names resolve in resources/">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="string_file" valueReference="401" causality="parameter" variability="fixed" initial="exact" description="String-table CSV (sections bit first, SI units); empty = one section of the pipe_* parameters">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="friction_states" valueReference="410" causality="output" variability="discrete" initial="calculated" description="Friction state of every node from the hook to the bit: S stick (elastic_constant: at rest within karnopp_velocity), U sliding up, D sliding down, R sliding while turning, F free: no wall contact (N = 0), so no friction acts (nodes are equally spaced within each pipe section)">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="1 5"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="1 5"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="58" dependencies="1 5"/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies="1 5"/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="121" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="121"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
