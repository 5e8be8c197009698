<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="DynamicTorqueDrag" instantiationToken="{b82c1a59-b2f7-8f2a-a4a0-af5cfce2bbc6}"
  description="Dynamic torque and drag of a drill string: hook displacement, WOB, top-drive speed and torque on bit in; hook load and surface torque out"
  generationTool="dynamic_torque_drag 0.1.0" version="0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="DynamicTorqueDrag" needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true"
    providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64Type name="Force" quantity="Force" unit="N" displayUnit="kN"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Pressure" quantity="Pressure" unit="Pa" displayUnit="bar"/>
    <Float64Type name="RateOfPenetration" quantity="Velocity" unit="m/s" displayUnit="m/h"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m" displayUnit="kN.m"/>
    <EnumerationType name="FrictionModel">
      <Item name="static" value="1" description="Static soft string (Johancsik)"/>
      <Item name="rigid" value="2" description="Rigid dynamic string (Miska)"/>
      <Item name="elastic_constant" value="3" description="Elastic string, constant friction direction"/>
      <Item name="elastic_karnopp" value="4" description="Elastic string, Karnopp friction (the paper's model)"/>
    </EnumerationType>
    <EnumerationType name="InitialFriction">
      <Item name="none" value="1" description="No friction at rest"/>
      <Item name="pick_up" value="2" description="Friction mobilised against upward motion"/>
      <Item name="slack_off" value="3" description="Friction mobilised against downward motion"/>
    </EnumerationType>
    <EnumerationType name="TopDriveModel">
      <Item name="kinematic" value="1" description="The top of the string turns at top_drive_speed, whatever the torque"/>
      <Item name="speed_controlled" value="2" description="Top-drive inertia with a PI speed loop towards top_drive_speed and a torque limit"/>
    </EnumerationType>
    <EnumerationType name="BitModel">
      <Item name="prescribed" value="1" description="The WOB is the wob input (negative: a pull on a stuck bit)"/>
      <Item name="on_bottom" value="2" description="The bit meets the hole bottom through the contact law; the WOB is an output and the bottom deepens at the drilling law's ROP"/>
    </EnumerationType>
    <EnumerationType name="Breakaway">
      <Item name="karnopp" value="1" description="A node breaking free slides at mu_d N at once (Karnopp, Eq. 7)"/>
      <Item name="static_in_band" value="2" description="A node breaking free keeps mu_s N until it leaves the band (Aarsnes &amp; Shor 2018); with a band of finite width the friction is velocity-weakening and strings stick and slip"/>
    </EnumerationType>
    <EnumerationType name="NormalForce">
      <Item name="soft_string" value="1" description="Eq. 4: tension x curvature, weight and the centripetal term"/>
      <Item name="weight_only" value="2" description="The weight component normal to the pipe, q g sin(inclination), as Aarsnes &amp; Shor 2018"/>
    </EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="2001" description="Simulation time" causality="independent" variability="continuous"/>
    <UInt64 name="node_count" valueReference="2000" description="Number of nodes of the mesh, hook to bit: the length of every profile_ array (it must agree with the mesh the parameters give)" causality="structuralParameter" variability="fixed" initial="exact" min="2" start="301"/>
    <Float64 name="hook_displacement" valueReference="1" description="Hook displacement, positive down (into the hole), 0 at the start; within 20 000 m either way, the deepest supported well" causality="input" variability="continuous" unit="m" min="-20000" max="20000" start="0.0"/>
    <Float64 name="wob" valueReference="2" description="Weight on bit (0 = off bottom, negative = pull on a stuck bit); the bit force is -wob; within 5 MN either way, beyond the weight of any string and the pull that parts 5-in S-135 pipe (3.1 MN)" causality="input" variability="continuous" declaredType="Force" unit="N" min="-5e6" max="5e6" start="0.0"/>
    <Float64 name="top_drive_speed" valueReference="3" description="Top-drive speed, positive clockwise seen from above: the speed of the top of the string (top_drive_model = kinematic) or the speed set point (speed_controlled); within 104.7 rad/s (1000 rpm) either way, four times the fastest top drives" causality="input" variability="continuous" declaredType="AngularVelocity" unit="rad/s" min="-104.71975511965977" max="104.71975511965977" start="0.0"/>
    <Float64 name="torque_on_bit" valueReference="4" description="Torque on bit, positive when it resists the drilling rotation (0 = off bottom); within 1e6 N.m either way, twenty times what bits take (some 50 kN.m)" causality="input" variability="continuous" declaredType="Torque" unit="N.m" min="-1e6" max="1e6" start="0.0"/>
    <Float64 name="hook_velocity" valueReference="5" description="Hook velocity, positive down, as the drawworks computes it (used when use_hook_velocity is set); within 10 m/s either way, beyond any drawworks (the fastest blocks travel about 2 m/s)" causality="input" variability="continuous" unit="m/s" min="-10" max="10" start="0.0"/>
    <Float64 name="hook_load" valueReference="10" description="Hook load: real axial force the hook exerts on the string, upward positive" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="bit_displacement" valueReference="11" description="Bit displacement since the start, positive down" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bit_velocity" valueReference="12" description="Bit velocity, positive down" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="stick_fraction" valueReference="13" description="Fraction of the nodes in wall contact (the hook node and contact-free nodes left out) that stick; 0 when no node touches the wall" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="min_effective_force" valueReference="14" description="Smallest effective axial force along the string (negative = compression)" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="max_effective_force" valueReference="15" description="Largest effective axial force along the string" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="string_stretch" valueReference="16" description="Change of the string's length since the start (bit minus hook displacement)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="standpipe_pressure" valueReference="17" description="Gauge pressure inside the pipe at the top of the string (surface lines not included)" causality="output" variability="continuous" initial="calculated" declaredType="Pressure" unit="Pa"/>
    <Float64 name="bottom_hole_pressure" valueReference="18" description="Gauge pressure in the annulus at the bit" causality="output" variability="continuous" initial="calculated" declaredType="Pressure" unit="Pa"/>
    <Float64 name="bit_pressure_drop" valueReference="19" description="Pressure drop across the bit nozzles" causality="output" variability="continuous" initial="calculated" declaredType="Pressure" unit="Pa"/>
    <Float64 name="pump_open_force" valueReference="20" description="Net downward force of the bit's pressure drop and jet on the string" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="surge_pressure" valueReference="1000" description="Surge pressure at the bit: the bottom-hole pressure change the pipe's motion makes (+ surge running in, - swab pulling out), from each segment's displaced flow and the mud's clinging (docs/surge.md); included in bottom_hole_pressure" causality="output" variability="continuous" initial="calculated" declaredType="Pressure" unit="Pa"/>
    <Float64 name="ecd_bit" valueReference="1001" description="Equivalent circulating density at the bit: annular pressure (back pressure, hydrostatic, friction, surge) over g TVD; 0 without mud" causality="output" variability="continuous" initial="calculated" unit="kg/m3"/>
    <Float64 name="ecd_shoe" valueReference="1002" description="Equivalent circulating density at the casing shoe (shoe_depth); 0 without a shoe or without mud" causality="output" variability="continuous" initial="calculated" unit="kg/m3"/>
    <Float64 name="surface_torque" valueReference="30" description="Surface torque: the torque the top drive exerts on the string" causality="output" variability="continuous" initial="calculated" declaredType="Torque" unit="N.m"/>
    <Float64 name="bit_rotary_speed" valueReference="31" description="Rotary speed of the bit" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity" unit="rad/s"/>
    <Float64 name="string_twist" valueReference="32" description="Twist of the string: top angle minus bit angle" causality="output" variability="continuous" initial="calculated" declaredType="Angle" unit="rad"/>
    <Float64 name="surface_rotary_speed" valueReference="33" description="Rotary speed of the top drive's quill (the top of the string)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity" unit="rad/s"/>
    <Float64 name="top_drive_torque" valueReference="34" description="Motor torque of the top drive (kinematic: equal to surface_torque)" causality="output" variability="continuous" initial="calculated" declaredType="Torque" unit="N.m"/>
    <Float64 name="max_torque" valueReference="35" description="Largest torque along the string" causality="output" variability="continuous" initial="calculated" declaredType="Torque" unit="N.m"/>
    <Float64 name="stick_slip_severity" valueReference="36" description="Stick-slip severity of the bit over the last severity_window seconds, (max - min) / (2 mean) of bit_rotary_speed as drilling logs report it: above 1 the bit stops (full stick-slip); 0 while it does not turn" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="bit_stick_fraction" valueReference="37" description="Share of the last severity_window seconds the bit stood still" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="buckling_margin_min" valueReference="40" description="Smallest buckling margin along the string: sinusoidal critical load minus compressive effective force (negative = buckled there)" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="buckling_margin_md" valueReference="41" description="Measured depth of the smallest buckling margin: where the string buckles first" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_utilisation" valueReference="42" description="Largest von Mises stress (tension, bending in curved hole, torque, pressures) over yield_strength along the string" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="max_utilisation_md" valueReference="43" description="Measured depth of max_utilisation" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wob_downhole" valueReference="50" description="Weight on bit at the bit: the contact law's (bit_model = on_bottom) or the wob input (prescribed)" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="rop" valueReference="51" description="Rate of penetration: how fast the hole bottom deepens, from the drilling law (on_bottom); 0 with a prescribed WOB" causality="output" variability="continuous" initial="calculated" declaredType="RateOfPenetration" unit="m/s"/>
    <Float64 name="hole_depth" valueReference="52" description="Depth (MD) of the hole bottom (on_bottom); prescribed: the bit's starting depth" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="bit_torque" valueReference="53" description="Torque on bit: the bit-torque law mu_b WOB D_bit / 3 while the bit turns on bottom (on_bottom), else the torque_on_bit input (prescribed)" causality="output" variability="continuous" initial="calculated" declaredType="Torque" unit="N.m"/>
    <Float64 name="mu_static" valueReference="100" description="Maximum sticking friction factor (Karnopp), at least mu_dynamic; above 1 runs with a warning" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.25"/>
    <Float64 name="mu_dynamic" valueReference="101" description="Sliding friction factor; above 1 runs with a warning (at 2 a 90 deg build already multiplies the tension by exp(2 pi/2) = 23)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.2"/>
    <Float64 name="karnopp_velocity" valueReference="102" description="Karnopp velocity band: |v| below it counts as at rest; above 0.01 m/s, the slowest real motion (ROP 36 m/h), runs with a warning (slow sliding then counts as sticking, as in the wide stick bands of torsional stick-slip studies); at most 1 m/s, a trip's speed" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-8" max="1" start="0.0001"/>
    <Float64 name="karnopp_angular_velocity" valueReference="108" description="Band on the angular speed while the string turns (Aarsnes &amp; Shor's omega_c, 1.5 rad/s in their cases): a node counts as at rest when its slip speed is below this times its contact radius; 0 (default) = karnopp_velocity; at most 10 rad/s (95 rpm)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" unit="rad/s" min="0" max="10" start="0.0"/>
    <Float64 name="shoe_depth" valueReference="103" description="Casing shoe (MD): cased-hole friction factors above, open-hole below; 0 = no casing, mu_static and mu_dynamic everywhere" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="20000" start="0.0"/>
    <Float64 name="mu_cased" valueReference="104" description="Sliding friction factor in cased hole (above shoe_depth)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.2"/>
    <Float64 name="mu_open" valueReference="105" description="Sliding friction factor in open hole (below shoe_depth)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.3"/>
    <Float64 name="mu_cased_static" valueReference="106" description="Maximum sticking friction factor in cased hole (above shoe_depth)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.25"/>
    <Float64 name="mu_open_static" valueReference="107" description="Maximum sticking friction factor in open hole (below shoe_depth)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.35"/>
    <Float64 name="kop_depth" valueReference="110" description="Kick-off depth (MD) of the built-in profile; the build must end above total_depth" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="20000" start="1000.0"/>
    <Float64 name="build_radius" valueReference="111" description="Radius of the build section of the built-in profile (10 m: the tightest short-radius wells); at least 10 segment lengths, see segment_length" causality="parameter" variability="fixed" initial="exact" unit="m" min="10" max="100000" start="300.0"/>
    <Float64 name="final_inclination" valueReference="112" description="Inclination after the build of the built-in profile" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" unit="rad" min="0" max="3.141592653589793" start="1.5707963267948966"/>
    <Float64 name="azimuth" valueReference="113" description="Azimuth of the built-in profile" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    <Float64 name="total_depth" valueReference="114" description="Total depth (MD) of the hole of the built-in profile (it may end inside the build; 20 km: beyond the longest wells, about 15 km MD)" causality="parameter" variability="fixed" initial="exact" unit="m" min="10" max="20000" start="2700.0"/>
    <Float64 name="bit_depth" valueReference="115" description="Bit depth (MD along the well path): the string hangs from the surface to here; 0 = at the well's total depth" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="20000" start="0.0"/>
    <Float64 name="pipe_od" valueReference="120" description="Pipe outer diameter (one-section string); below hole_diameter" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="1" start="0.127"/>
    <Float64 name="pipe_id" valueReference="121" description="Pipe inner diameter (one-section string); below pipe_od" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="1" start="0.1086104"/>
    <Float64 name="pipe_linear_mass" valueReference="122" description="Pipe mass per length in air, tool joints included (3/4-inch coiled tubing about 0.5, 11-inch collars about 450); over the steel area it must give 1000-20000 kg/m3" causality="parameter" variability="fixed" initial="exact" unit="kg/m" min="0.1" max="1000" start="29.05"/>
    <Float64 name="young_modulus" valueReference="123" description="Young's modulus of the pipe (composite about 2e10, steel 2.07e11)" causality="parameter" variability="fixed" initial="exact" declaredType="Pressure" unit="Pa" min="1e10" max="4e11" start="207000000000.0"/>
    <Float64 name="poisson_ratio" valueReference="124" description="Poisson ratio of the pipe (below 0.5, the incompressible limit)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="0.49" start="0.3"/>
    <Float64 name="yield_strength" valueReference="126" description="Minimum yield strength of the pipe grade (default G-105, 724 MPa; API grades E-75 to V-150 span 517-1034 MPa); from 1e8 Pa, a third of aluminium drill pipe's 300 MPa, the weakest pipe made, to 2e9 Pa, the strongest (maraging) steels" causality="parameter" variability="fixed" initial="exact" declaredType="Pressure" unit="Pa" min="1e8" max="2e9" start="723949485.0"/>
    <Float64 name="stand_length" valueReference="1102" description="Length of one stand: what a change of stands_removed takes off or adds at the top of the string; from a single range-1 joint (about 5.5 m) to three range-3 joints (about 45 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1" max="50" start="28.0"/>
    <Float64 name="slips_load" valueReference="1103" description="Load of the string on the slips while in_slips: the real axial force at its top, which the hook carries otherwise (hook_load is 0 in the slips); 0 on the hook" causality="output" variability="continuous" initial="calculated" declaredType="Force" unit="N"/>
    <Float64 name="bit_measured_depth" valueReference="1104" description="Measured depth of the bit now: where it started (the parameter bit_depth, or the well's total depth) plus its displacement since then; a connection does not move it" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="top_displacement" valueReference="1105" description="Position of the string's top in the hook's frame (+ down, 0 where hook_displacement started): in the slips where they hold it; the hook meets the string's top there before in_slips turns false" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="steel_density" valueReference="125" description="Steel density: the string displaces pipe_linear_mass / steel_density of mud per length, tool joints included (buoyancy)" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="1000" max="20000" start="7850.0"/>
    <Float64 name="shear_modulus" valueReference="127" description="Shear modulus of the pipe; 0 = young_modulus / (2 (1 + poisson_ratio)) (steel 7.96e10); otherwise 1e9 to 2e11 Pa: isotropic pipe has E/3 to E/2, so 3.3e9 for the softest young_modulus to 2e11 for the stiffest, composite pipe down to about E/10" causality="parameter" variability="fixed" initial="exact" declaredType="Pressure" unit="Pa" min="0" max="2e11" start="0.0"/>
    <Float64 name="contact_radius" valueReference="128" description="Radius at which the pipe touches the wall (tool-joint OD / 2 where joints touch, 0.084 m for 5-in pipe's 6-5/8-in joints); 0 = pipe_od / 2; at most 0.5 m, half the largest pipe_od" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="0.5" start="0.0"/>
    <Float64 name="hole_diameter" valueReference="130" description="Hole diameter (annulus; also the clearance of the buckling check, with or without mud); above every pipe OD" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="2" start="0.21589999999999998"/>
    <Float64 name="mud_density" valueReference="131" description="Mud density; above steel (7850 kg/m3) runs with a warning" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="1" max="20000" start="1100.0"/>
    <Float64 name="plastic_viscosity" valueReference="132" description="Bingham plastic viscosity PV (water 1e-3)" causality="parameter" variability="fixed" initial="exact" unit="Pa.s" min="1e-4" max="1" start="0.02"/>
    <Float64 name="yield_point" valueReference="133" description="Bingham yield point YP (drilling muds up to about 25 Pa)" causality="parameter" variability="fixed" initial="exact" declaredType="Pressure" unit="Pa" min="0" max="100" start="3.0"/>
    <Float64 name="pump_rate" valueReference="134" description="Pump rate (down the pipe, up the annulus); held over each step, the flow steady at once; 0.2 m3/s = 3200 gal/min, beyond the largest rig pumps" causality="input" variability="continuous" unit="m3/s" min="0" max="0.2" start="0.0"/>
    <Float64 name="annulus_back_pressure" valueReference="135" description="Annular pressure at surface (gauge): not below vacuum (-1 atm), at most 1000 bar (a 15 000 psi BOP)" causality="parameter" variability="fixed" initial="exact" declaredType="Pressure" unit="Pa" min="-101325" max="1e8" start="0.0"/>
    <Float64 name="pipe_drag_coefficient" valueReference="136" description="Viscous mud drag on the moving pipe per length and velocity (0 = paper's model; about 1e3 damps the paper's vertical section critically); drag x max_time_step must stay below the linear mass, or one step would reverse a velocity" causality="parameter" variability="fixed" initial="exact" unit="N.s/m2" min="0" max="10000" start="0.0"/>
    <Float64 name="mud_damping_scale" valueReference="138" description="Scale of the laminar Couette drag of the mud (plastic viscosity) on the moving and turning pipe, on with the fluid: 1 = the formula (2 pi PV / ln(r_h/r_p) axially, 4 pi PV r_p2 r_h2 / (r_h2 - r_p2) in rotation; 0.24 N.s/m2 and 1.6e-3 N.m.s/rad per m for 5-in pipe in an 8.5-in hole at 20 cP), 0 = none; at most 1000" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="1000" start="1.0"/>
    <Float64 name="bit_nozzle_area" valueReference="137" description="Total flow area of the bit nozzles (0 = no bit pressure drop; bits have 2e-4 to 1.5e-3 m2, 0.3-2.3 in2); otherwise at least 2e-5 m2 (one 7/32-in nozzle, the smallest made) and at most 5e-3 m2 (six 1-1/4-in nozzles, beyond the largest bits)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" max="0.005" start="0.0"/>
    <Float64 name="fann_600" valueReference="1003" description="Fann 35 dial reading at 600 rpm of the mud report; &gt; 0: the mud (the pumps' friction losses and the surge) is the API RP 13D Herschel-Bulkley fluid of fann_600, fann_300, fann_6, fann_3 (power law with fann_6 = fann_3 = 0); 0 = the Bingham plastic of plastic_viscosity and yield_point; the dial reads 0-300" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="300" start="0.0"/>
    <Float64 name="fann_300" valueReference="1004" description="Fann 35 dial reading at 300 rpm (below fann_600; used when fann_600 &gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="300" start="0.0"/>
    <Float64 name="fann_6" valueReference="1005" description="Fann 35 dial reading at 6 rpm (between fann_3 and 2 fann_3: the yield stress 2 fann_3 - fann_6 is not negative)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="300" start="0.0"/>
    <Float64 name="fann_3" valueReference="1006" description="Fann 35 dial reading at 3 rpm" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="300" start="0.0"/>
    <Float64 name="top_drive_inertia" valueReference="150" description="Rotating inertia of the top drive at the quill (speed_controlled): motor rotors of 10-30 kg.m2 through gearboxes of 8-10 give 500-3000 kg.m2; at most 1e4, three times the largest; 0 = the top node alone" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="10000" start="2000.0"/>
    <Float64 name="speed_loop_p_gain" valueReference="151" description="Proportional gain of the top drive's speed loop, in impedance units: the pipe's torsional impedance J_p sqrt(G rho) is about 300 N.m.s/rad for 5-in pipe, 700 for 6-5/8-in; soft-torque drives match it, stiff drives use 30-100 times it (default 3e4); at most 1e6, over 1000 times the largest pipe's, where a drive is kinematic (the P term is implicit, so any gain is stable)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0" max="1e6" start="30000.0"/>
    <Float64 name="speed_loop_i_gain" valueReference="152" description="Integral gain of the top drive's speed loop: speed_loop_p_gain times the integral corner frequency, 0.5-2 rad/s in drives (default 1 rad/s); at most 1e7, a 10 rad/s corner on the largest proportional gain" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" min="0" max="1e7" start="30000.0"/>
    <Float64 name="top_drive_torque_limit" valueReference="153" description="Largest motor torque of the top drive (speed_controlled): top drives deliver 30-150 kN.m (250 kN.m to make up joints); 100 N.m (turns no string) to 1e6 N.m (no limit in practice)" causality="parameter" variability="fixed" initial="exact" declaredType="Torque" unit="N.m" min="100" max="1e6" start="60000.0"/>
    <Float64 name="torsional_damping" valueReference="154" description="Viscous moment of the mud on the turning pipe per metre of string and rad/s (0 = none): laminar Couette flow of a 20 cP mud between 5-in pipe and an 8.5-in hole gives 1.6e-3; at most 100, and torsional_damping x max_time_step must stay below the pipe's polar inertia per length (0.093 kg.m2/m for 5-in pipe), or one step would reverse a rotation" causality="parameter" variability="fixed" initial="exact" unit="N.s/rad" min="0" max="100" start="0.0"/>
    <Float64 name="torsional_damping_rate" valueReference="157" description="Viscous damping of the rotation in proportion to the pipe's polar inertia: moment -k_t rho J omega per length (Aarsnes &amp; Shor's k_t as a rate; their code's well B applies 0.083/s); 0 = none; at most 100/s, and its product with max_time_step must stay below 1" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0" max="100" start="0.0"/>
    <Float64 name="severity_window" valueReference="158" description="Moving window of stick_slip_severity and bit_stick_fraction (drilling logs use 5-30 s, a few stick-slip periods); from 0.01 s to 600 s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.01" max="600" start="10.0"/>
    <Float64 name="internal_damping" valueReference="155" description="Retardation time eta of the torsional strain rate (Kelvin-Voigt): torque G J (dtheta/ds + eta domega/ds); it damps a torsional wave of angular frequency W by the ratio eta W / 2, so the mesh's shortest waves most (see docs/rotation.md); 0 = none; at most 1e-2 s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="0.01" start="0.0"/>
    <Float64 name="set_point_filter_time" valueReference="156" description="Time constant of a first-order filter on the speed loop's set point (speed_controlled; Aarsnes &amp; Shor 2018 use 1 s); 0 = none; at most 100 s" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" max="100" start="0.0"/>
    <Float64 name="bottom_offset" valueReference="160" description="Hole bottom below the bit at the start (bit_model = on_bottom; 0 = on bottom); at most 100 m, three stands: a bit further off bottom is tripping, not drilling" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" max="100" start="0.0"/>
    <Float64 name="bit_diameter" valueReference="161" description="Bit diameter D_bit of the drilling and torque laws (8.5 in default); from slim-hole bits (3 7/8 in, 0.098 m) to 36-in spud bits (0.91 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.05" max="1" start="0.21589999999999998"/>
    <Float64 name="contact_stiffness" valueReference="162" description="Stiffness k of the rock under the bit (one-sided penalty contact, WOB = k penetration + c rate); 1e8 = 1 mm per 100 kN; from 1e5 (1 m per 100 kN, softer than any formation) to 1e11 (four times the bit body's own EA/L, about 2.5e10); the explicit scheme may refuse less, naming the largest stable k" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="100000" max="1e11" start="100000000.0"/>
    <Float64 name="contact_damping" valueReference="163" description="Damping c of the bit-rock contact, on the rate of penetration (1e5: close to the pipe's impedance 1.4e5, so a tag hardly reflects); at most 1e7, 70 times that impedance, beyond which the damper glues the bit to the rock" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1e7" start="100000.0"/>
    <Float64 name="specific_energy" valueReference="164" description="Intrinsic specific energy eps of the rock (Detournay, Richard &amp; Shepherd 2008 drilling law: depth of cut per revolution (WOB - wob_threshold) / (cutting_ratio eps D_bit/2)); 175 MPa = soft formation, 35.7 m/h at 100 kN and 150 rpm; hard formation 400 MPa; from 1 MPa (clay) to 2 GPa (three times the strongest rock's compressive strength)" causality="parameter" variability="fixed" initial="exact" declaredType="Pressure" unit="Pa" min="1e6" max="2e9" start="175000000.0"/>
    <Float64 name="wob_threshold" valueReference="165" description="WOB W* that saturates the contact of the cutters' wear flats; below it the bit does not cut (soft formation 40 kN, hard 60 kN); at most 1000 kN, above any bit's rated WOB (a 26-in bit takes about 450 kN)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" unit="N" min="0" max="1e6" start="40000.0"/>
    <Float64 name="cutting_ratio" valueReference="166" description="Cutter force-inclination ratio zeta = tan(back rake + interface friction angle) of the drilling law (0.5-1 measured); 0.1-5 spans angles of 6-79 deg" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.1" max="5" start="0.8"/>
    <Float64 name="bit_friction" valueReference="167" description="Bit-specific coefficient of sliding friction mu_b of the torque law TOB = mu_b WOB D_bit / 3 (Pessier &amp; Fear, SPE 24584, 1992: roller cones about 0.2, PDC bits 0.5-1.5)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0" max="2" start="0.5"/>
    <Float64 name="motor_speed" valueReference="168" description="Speed of the downhole mud motor relative to the string, added to the string's speed at the bit (150 rpm: a positive-displacement motor at its drilling flow; 0 = no motor); at most 150 rad/s (1430 rpm), beyond turbodrills' 500-1000 rpm" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" unit="rad/s" min="0" max="150" start="15.707963267948966"/>
    <Float64 name="oscillator_force" valueReference="169" description="Amplitude of an oscillating axial force at the bit (an agitator's pressure pulses on the pump-open area; no shock tool), pushing the string's bottom down by oscillator_force sin(2 pi oscillator_frequency t), on bottom only (0 = none); pulses of 2-5 MPa on 0.01-0.02 m2 give 20-100 kN; at most 1000 kN, as wob_threshold" causality="parameter" variability="fixed" initial="exact" declaredType="Force" unit="N" min="0" max="1e6" start="0.0"/>
    <Float64 name="oscillator_frequency" valueReference="170" description="Frequency of the oscillating force at the bit (agitators 5-25 Hz at drilling flow; the paper's vibrating WOB 1-2 Hz); 0.01-100 Hz: above, the 9 m grid (highest axial mode about 180 Hz) no longer resolves it" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.01" max="100" start="1.0"/>
    <Float64 name="segment_length" valueReference="140" description="Largest segment length ds, at most a tenth of the well's smallest radius of curvature (a segment turns &lt;= 0.1 rad: its chord is within 0.05 % of the arc) and of the string length (&gt;= 10 segments: the fundamental axial period within 0.1 %)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.1" max="100" start="9.0"/>
    <Float64 name="max_time_step" valueReference="141" description="Largest internal time step, at most the CFL limit segment_length / wave speed; at least 1e-6 s (200 times finer than the paper's 2e-4 s), and a communication step needing more than 1e9 node updates (several seconds of computing) is refused, so no fmi2DoStep runs unbounded" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.0002"/>
    <Enumeration name="friction_model" valueReference="200" description="Which model runs" causality="parameter" variability="fixed" initial="exact" declaredType="FrictionModel" min="1" max="4" start="4"/>
    <Enumeration name="initial_friction" valueReference="201" description="Friction state of the string at rest at the start" causality="parameter" variability="fixed" initial="exact" declaredType="InitialFriction" min="1" max="3" start="2"/>
    <Enumeration name="top_drive_model" valueReference="202" description="How the top of the string turns" causality="parameter" variability="fixed" initial="exact" declaredType="TopDriveModel" min="1" max="2" start="1"/>
    <Enumeration name="bit_model" valueReference="203" description="How the WOB arises: the wob input, or the bit on the hole bottom (contact, drilling and bit-torque laws; needs an elastic friction_model)" causality="parameter" variability="fixed" initial="exact" declaredType="BitModel" min="1" max="2" start="1"/>
    <Enumeration name="breakaway" valueReference="204" description="Friction of a node breaking free inside the Karnopp band" causality="parameter" variability="fixed" initial="exact" declaredType="Breakaway" min="1" max="2" start="1"/>
    <Enumeration name="normal_force" valueReference="205" description="Normal force of the wall friction" causality="parameter" variability="fixed" initial="exact" declaredType="NormalForce" min="1" max="2" start="1"/>
    <Int32 name="friction_model_index" valueReference="210" description="friction_model as an Integer (1 static, 2 rigid, 3 elastic_constant, 4 elastic_karnopp), for importers without Enumerations (OSP libcosim); one value with friction_model" causality="parameter" variability="fixed" initial="exact" min="1" max="4" start="4"/>
    <Int32 name="initial_friction_index" valueReference="211" description="initial_friction as an Integer (1 none, 2 pick_up, 3 slack_off), for importers without Enumerations (OSP libcosim); one value with initial_friction" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="2"/>
    <Int32 name="top_drive_model_index" valueReference="212" description="top_drive_model as an Integer (1 kinematic, 2 speed_controlled), for importers without Enumerations (OSP libcosim); one value with top_drive_model" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="bit_model_index" valueReference="213" description="bit_model as an Integer (1 prescribed, 2 on_bottom), for importers without Enumerations (OSP libcosim); one value with bit_model" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="breakaway_index" valueReference="214" description="breakaway as an Integer (1 karnopp, 2 static_in_band), for importers without Enumerations (OSP libcosim); one value with breakaway" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="normal_force_index" valueReference="215" description="normal_force as an Integer (1 soft_string, 2 weight_only), for importers without Enumerations (OSP libcosim); one value with normal_force" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="stands_removed" valueReference="1101" description="Stands of stand_length taken off the top of the string since the start (negative: added); may change only while in_slips; the string loses or gains the pipe at its top at the next step, its state carried over (docs/rig.md)" causality="input" variability="discrete" min="-1000" max="1000" start="0"/>
    <Boolean name="fluid_enabled" valueReference="300" description="String in mud (buoyancy, pressures); false = in air" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="float_valve" valueReference="1007" description="A float valve closes the string's lower end: the moving pipe sends all the mud it displaces up the annulus; false = open end, the displaced mud splits between bore and annulus with equal pressure drops while the pumps are off" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="helically_buckled" valueReference="310" description="Whether any node is helically buckled: soft-string results are not trustworthy beyond helical buckling" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="on_bottom" valueReference="311" description="Whether the bit is on bottom: pushes on the rock (on_bottom), or a prescribed WOB above 0; false while the bit hangs free (the tag is its change to true)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="in_slips" valueReference="1100" description="The slips hold the string's top at rest where it is: hook_load is 0 and slips_load carries the string, the hook inputs are not followed; turning false, the hook takes the string's top where the hook is then (docs/rig.md)" causality="input" variability="discrete" start="false"/>
    <Boolean name="use_hook_velocity" valueReference="301" description="The master passes hook_velocity: over a step the hook moves from where it is to hook_displacement + hook_velocity x step (no lag, no jump); false = it moves to hook_displacement" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="automatic_time_step" valueReference="302" description="The model chooses the internal time step in place of max_time_step: 0.9 x the CFL limit, and on bottom no more than the bit contact's stability limit (8x fewer steps than 2e-4 s in the paper's case; stable hook loads within 0.15 %, see docs/speed.md); false = max_time_step" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="survey_file" valueReference="400" description="Survey: CSV (md, inclination, azimuth in m, deg, deg) or WITSML 1.4.1/2.0 trajectory XML (values in their uom); empty = the built-in profile; relative names resolve in resources/" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="string_file" valueReference="401" description="String-table CSV (sections bit first, SI units); empty = one section of the pipe_* parameters" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="friction_states" valueReference="410" description="Friction state of every node from the hook to the bit: S stick (elastic_constant: at rest within karnopp_velocity), U sliding up, D sliding down, R sliding while turning, F free: no wall contact (N = 0), so no friction acts (nodes are equally spaced within each pipe section)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="profile_md" valueReference="2010" description="Measured depth of each node" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension valueReference="2000"/>
    </Float64>
    <Float64 name="profile_effective_force" valueReference="2011" description="Effective axial force at each node (mean of the adjacent segments; tension positive)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension valueReference="2000"/>
    </Float64>
    <Float64 name="profile_contact_force" valueReference="2012" description="Wall contact force per length at each node (mean of the adjacent segments)" causality="output" variability="continuous" initial="calculated" unit="N/m">
      <Dimension valueReference="2000"/>
    </Float64>
    <Float64 name="profile_torque" valueReference="2013" description="Torque at each node (mean of the adjacent segments)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension valueReference="2000"/>
    </Float64>
    <Float64 name="profile_rotary_speed" valueReference="2014" description="Rotary speed of each node" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension valueReference="2000"/>
    </Float64>
    <Float64 name="profile_surge_pressure" valueReference="2015" description="Surge (+) or swab (-) pressure in the annulus at each node, from the pipe's motion" causality="output" variability="continuous" initial="calculated" unit="Pa">
      <Dimension valueReference="2000"/>
    </Float64>
    <Int32 name="profile_friction_state" valueReference="2020" description="Friction state of each node: 0 stick, -1 sliding up, 1 sliding down, 2 sliding mainly by rotation, 3 free (no wall contact)" causality="output" variability="discrete" initial="calculated">
      <Dimension valueReference="2000"/>
    </Int32>
    <Int32 name="profile_buckling_state" valueReference="2021" description="Buckling state of each node: 0 none, 1 sinusoidal, 2 helical" causality="output" variability="discrete" initial="calculated">
      <Dimension valueReference="2000"/>
    </Int32>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies="1 5"/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies="1 5"/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="1000" dependencies=""/>
    <Output valueReference="1001" dependencies=""/>
    <Output valueReference="1002" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="1103" dependencies="1 5"/>
    <Output valueReference="1104" dependencies=""/>
    <Output valueReference="1105" dependencies="1 5"/>
    <Output valueReference="310" dependencies=""/>
    <Output valueReference="311" dependencies=""/>
    <Output valueReference="410" dependencies=""/>
    <Output valueReference="2010"/>
    <Output valueReference="2011"/>
    <Output valueReference="2012"/>
    <Output valueReference="2013"/>
    <Output valueReference="2014"/>
    <Output valueReference="2015"/>
    <Output valueReference="2020"/>
    <Output valueReference="2021"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="1000"/>
    <InitialUnknown valueReference="1001"/>
    <InitialUnknown valueReference="1002"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="1103"/>
    <InitialUnknown valueReference="1104"/>
    <InitialUnknown valueReference="1105"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="410"/>
    <InitialUnknown valueReference="2010"/>
    <InitialUnknown valueReference="2011"/>
    <InitialUnknown valueReference="2012"/>
    <InitialUnknown valueReference="2013"/>
    <InitialUnknown valueReference="2014"/>
    <InitialUnknown valueReference="2015"/>
    <InitialUnknown valueReference="2020"/>
    <InitialUnknown valueReference="2021"/>
  </ModelStructure>
</fmiModelDescription>
