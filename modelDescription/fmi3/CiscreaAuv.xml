<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CiscreaAuv" instantiationToken="{80a8878e-6661-565d-9a79-a9d0f80228db}" description="Ciscrea AUV: 6-DOF Fossen model (paper eqs. 1-7) with thruster saturation, dead zone and lag and an ocean current; internal RK4" author="The Ciscrea FMU developers" version="0.1.0" copyright="The Ciscrea FMU developers" license="MIT OR Apache-2.0" generationTool="fmu-exporter 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="CiscreaAuv" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CiscreaAuv" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Progress and events of the model (initialization, sample instants)"/>
    <Category name="logStatusWarning" description="Why a call returned fmi2Warning (clamped inputs, slow sampling)"/>
    <Category name="logStatusError" description="Why a call returned fmi2Error (bad arguments or values, wrong state)"/>
    <Category name="logStatusFatal" description="Why a call returned fmi2Fatal (a bug in the model: a caught panic)"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="thruster_cmd" valueReference="1" description="[1] Command of thruster 1 (front starboard), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning; [2] Command of thruster 2 (front port), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning; [3] Command of thruster 3 (rear starboard), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning; [4] Command of thruster 4 (rear port), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning; [5] Command of thruster 5 (starboard vertical), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning; [6] Command of thruster 6 (port vertical), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous" unit="1" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="current_north" valueReference="7" description="Ocean current towards north, NED, irrotational and uniform (tau_env)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="current_east" valueReference="8" description="Ocean current towards east, NED, irrotational and uniform (tau_env)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="current_down" valueReference="9" description="Ocean current towards down, NED, irrotational and uniform (tau_env)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="x" valueReference="10" description="North position in NED (eta_1)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="y" valueReference="11" description="East position in NED (eta_2)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="z" valueReference="12" description="Depth, NED down (eta_3)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="phi" valueReference="13" description="Roll angle phi (zyx Euler, from the attitude quaternion)" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="theta" valueReference="14" description="Pitch angle theta (zyx Euler, from the attitude quaternion)" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="psi" valueReference="15" description="Yaw angle psi in (-pi, pi] (zyx Euler, from the attitude quaternion)" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="u" valueReference="16" description="Surge velocity, body frame (nu_1)" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="v" valueReference="17" description="Sway velocity, body frame (nu_2)" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="w" valueReference="18" description="Heave velocity, body frame (nu_3)" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="p" valueReference="19" description="Roll rate, body frame (nu_4)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="q" valueReference="20" description="Pitch rate, body frame (nu_5)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="r" valueReference="21" description="Yaw rate, body frame (nu_6)" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="thrust" valueReference="22" description="[1] Thrust delivered by thruster 1 (front starboard), after saturation, dead zone and lag; [2] Thrust delivered by thruster 2 (front port), after saturation, dead zone and lag; [3] Thrust delivered by thruster 3 (rear starboard), after saturation, dead zone and lag; [4] Thrust delivered by thruster 4 (rear port), after saturation, dead zone and lag; [5] Thrust delivered by thruster 5 (starboard vertical), after saturation, dead zone and lag; [6] Thrust delivered by thruster 6 (port vertical), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated" declaredType="Force">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="mass" valueReference="100" description="Rigid-body mass m (M_RB, eq. 2) [paper: Table 1: weight in air 15.56 kg]" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="15.56"/>
    <Float64 name="gravity" valueReference="101" description="Gravitational acceleration g (W = m g, eq. 4) [assumed: standard gravity, rounded]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" start="9.81"/>
    <Float64 name="buoyancy" valueReference="102" description="Buoyancy B = rho g vol (eq. 4); B &lt; m g sinks [derived: B = W = m g: neutral vehicle (paper: CB and CG together)]" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" start="152.64360000000002"/>
    <Float64 name="inertia_xx" valueReference="103" description="Moment of inertia Ixx about the body origin (M_RB, eq. 2) [derived: uniform box of Table 1's mass and size (0.525 x 0.406 x 0.395 m): I = m/12 (b^2 + c^2)]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.416"/>
    <Float64 name="inertia_yy" valueReference="104" description="Moment of inertia Iyy about the body origin (M_RB, eq. 2) [derived: uniform box of Table 1's mass and size (0.525 x 0.406 x 0.395 m): I = m/12 (b^2 + c^2)]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.56"/>
    <Float64 name="inertia_zz" valueReference="105" description="Moment of inertia Izz about the body origin (M_RB, eq. 2) [derived: uniform box of Table 1's mass and size (0.525 x 0.406 x 0.395 m): I = m/12 (b^2 + c^2)]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.571"/>
    <Float64 name="added_mass_u" valueReference="106" description="Added mass in surge, -X_udot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="8.0"/>
    <Float64 name="added_mass_v" valueReference="107" description="Added mass in sway, -Y_vdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="12.0"/>
    <Float64 name="added_mass_w" valueReference="108" description="Added mass in heave, -Z_wdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="20.0"/>
    <Float64 name="added_mass_p" valueReference="109" description="Added inertia in roll, -K_pdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.1"/>
    <Float64 name="added_mass_q" valueReference="110" description="Added inertia in pitch, -M_qdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.1"/>
    <Float64 name="added_mass_r" valueReference="111" description="Added inertia in yaw, -N_rdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.15"/>
    <Float64 name="damping_linear_u" valueReference="112" description="Linear damping in surge (D_L, eq. 6) [derived: 20 % (linear) / 80 % (quadratic) of the four horizontal thrusters' full surge force 41.6 N at Table 1's top speed 2 kn = 1.029 m/s: D_L = 0.2 F/u, D_N = 0.8 F/u^2]" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="8.09"/>
    <Float64 name="damping_linear_v" valueReference="113" description="Linear damping in sway (D_L, eq. 6) [derived: 20 % / 80 % of the full sway force 41.6 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/v, D_N = 0.8 F/v^2]" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="16.18"/>
    <Float64 name="damping_linear_w" valueReference="114" description="Linear damping in heave (D_L, eq. 6) [derived: 20 % / 80 % of the two vertical thrusters' 29.4 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/w, D_N = 0.8 F/w^2]" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="11.44"/>
    <Float64 name="damping_linear_p" valueReference="115" description="Linear damping in roll (D_L, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s" min="0.0" start="1.94"/>
    <Float64 name="damping_linear_q" valueReference="116" description="Linear damping in pitch (D_L, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s" min="0.0" start="1.94"/>
    <Float64 name="damping_linear_r" valueReference="117" description="Linear damping in yaw (D_L, eq. 6) [derived: 20 % / 80 % of the full yaw moment 14.6 N m at an assumed top yaw rate of 1.5 rad/s: D_L = 0.2 N/r, D_N = 0.8 N/r^2]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s" min="0.0" start="1.94"/>
    <Float64 name="damping_quadratic_u" valueReference="118" description="Quadratic damping in surge (D_N, eq. 6) [derived: 20 % (linear) / 80 % (quadratic) of the four horizontal thrusters' full surge force 41.6 N at Table 1's top speed 2 kn = 1.029 m/s: D_L = 0.2 F/u, D_N = 0.8 F/u^2]" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" start="31.44"/>
    <Float64 name="damping_quadratic_v" valueReference="119" description="Quadratic damping in sway (D_N, eq. 6) [derived: 20 % / 80 % of the full sway force 41.6 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/v, D_N = 0.8 F/v^2]" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" start="125.77"/>
    <Float64 name="damping_quadratic_w" valueReference="120" description="Quadratic damping in heave (D_N, eq. 6) [derived: 20 % / 80 % of the two vertical thrusters' 29.4 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/w, D_N = 0.8 F/w^2]" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" start="88.93"/>
    <Float64 name="damping_quadratic_p" valueReference="121" description="Quadratic damping in roll (D_N, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2" min="0.0" start="5.18"/>
    <Float64 name="damping_quadratic_q" valueReference="122" description="Quadratic damping in pitch (D_N, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2" min="0.0" start="5.18"/>
    <Float64 name="damping_quadratic_r" valueReference="123" description="Quadratic damping in yaw (D_N, eq. 6) [derived: 20 % / 80 % of the full yaw moment 14.6 N m at an assumed top yaw rate of 1.5 rad/s: D_L = 0.2 N/r, D_N = 0.8 N/r^2]" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2" min="0.0" start="5.18"/>
    <Float64 name="bg_x" valueReference="124" description="BG_x: CG relative to CB, forward (eq. 4) [paper: CB and CG together at the geometric centre]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="bg_y" valueReference="125" description="BG_y: CG relative to CB, starboard (eq. 4) [paper: CB and CG together at the geometric centre]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="bg_z" valueReference="126" description="BG_z: CG relative to CB, down; &gt; 0 is stable in roll and pitch (eq. 4) [paper: CB and CG together at the geometric centre]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="thrust_max" valueReference="127" description="Maximum thrust of each thruster, the same forward and reverse [assumed: 1.5 kgf, SeaBotix BTD150 class thruster]" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" start="14.71"/>
    <Float64 name="dead_zone" valueReference="128" description="Thruster dead zone d: |command| &lt;= d gives no thrust, above it T_max sign(c) (|c| - d) / (1 - d) [assumed: typical of small thrusters; 0 is ideal]" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="0.99" start="0.05"/>
    <Float64 name="thruster_time_constant" valueReference="129" description="Time constant of the thrusters' first-order lag (0: thrust follows the command instantly) [assumed: small-thruster spin-up, about 0.1 s; 0 is ideal]" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.1"/>
    <Float64 name="internal_step" valueReference="130" description="Fixed internal step of the RK4 integrator; communication steps are split into sub-steps of this size [derived: convergence study of the RK4 sub-steps: error &lt;&lt; 1 mm at 10 ms]" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="1.0" start="0.01"/>
    <Boolean name="coriolis_enabled" valueReference="131" description="Include the Coriolis-centripetal terms C_RB(nu) nu and C_A(nu_r) nu_r (eq. 2, 3) [paper: C_RB and C_A neglected at low speed, C(nu) = 0]" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="thruster_x" valueReference="132" description="[1] Thruster 1: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [2] Thruster 2: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [3] Thruster 3: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [4] Thruster 4: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [5] Thruster 5: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [6] Thruster 6: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.2 0.2 -0.2 -0.2 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="thruster_y" valueReference="133" description="[1] Thruster 1: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [2] Thruster 2: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [3] Thruster 3: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [4] Thruster 4: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [5] Thruster 5: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [6] Thruster 6: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.15 -0.15 0.15 -0.15 0.15 -0.15">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="thruster_z" valueReference="134" description="[1] Thruster 1: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [2] Thruster 2: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [3] Thruster 3: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [4] Thruster 4: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [5] Thruster 5: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [6] Thruster 6: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact" unit="m" min="-10.0" max="10.0" start="0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="thruster_heading" valueReference="135" description="[1] Thruster 1: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [2] Thruster 2: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [3] Thruster 3: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [4] Thruster 4: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [5] Thruster 5: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [6] Thruster 6: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.7853981633974483 0.7853981633974483 0.7853981633974483 -0.7853981633974483 0.0 0.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="thruster_pitch" valueReference="136" description="[1] Thruster 1: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [2] Thruster 2: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [3] Thruster 3: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [4] Thruster 4: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [5] Thruster 5: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]; [6] Thruster 6: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0 0.0 0.0 0.0 -1.5707963267948966 -1.5707963267948966">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="x0" valueReference="162" description="Initial north position x(0), NED [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="y0" valueReference="163" description="Initial east position y(0), NED [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="z0" valueReference="164" description="Initial depth z(0), NED (down) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="phi0" valueReference="165" description="Initial roll phi(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="theta0" valueReference="166" description="Initial pitch theta(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    <Float64 name="psi0" valueReference="167" description="Initial yaw psi(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    <Float64 name="u0" valueReference="168" description="Initial surge velocity u(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="v0" valueReference="169" description="Initial sway velocity v(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="w0" valueReference="170" description="Initial heave velocity w(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="p0" valueReference="171" description="Initial roll rate p(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="q0" valueReference="172" description="Initial pitch rate q(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="r0" valueReference="173" description="Initial yaw rate r(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="state.x" valueReference="174" description="Position north (NED), m" causality="local" variability="continuous" initial="calculated" unit="m" nominal="1.0"/>
    <Float64 name="state.y" valueReference="175" description="Position east (NED), m" causality="local" variability="continuous" initial="calculated" unit="m" nominal="1.0"/>
    <Float64 name="state.z" valueReference="176" description="Position down (NED), m" causality="local" variability="continuous" initial="calculated" unit="m" nominal="1.0"/>
    <Float64 name="state.q_w" valueReference="177" description="Attitude quaternion body -&gt; NED, scalar part" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1.0"/>
    <Float64 name="state.q_x" valueReference="178" description="Attitude quaternion body -&gt; NED, x of the vector part" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1.0"/>
    <Float64 name="state.q_y" valueReference="179" description="Attitude quaternion body -&gt; NED, y of the vector part" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1.0"/>
    <Float64 name="state.q_z" valueReference="180" description="Attitude quaternion body -&gt; NED, z of the vector part" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1.0"/>
    <Float64 name="state.u" valueReference="181" description="Surge velocity (body), m/s" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="1.0"/>
    <Float64 name="state.v" valueReference="182" description="Sway velocity (body), m/s" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="1.0"/>
    <Float64 name="state.w" valueReference="183" description="Heave velocity (body), m/s" causality="local" variability="continuous" initial="calculated" unit="m/s" nominal="1.0"/>
    <Float64 name="state.p" valueReference="184" description="Roll rate (body), rad/s" causality="local" variability="continuous" initial="calculated" unit="rad/s" nominal="1.0"/>
    <Float64 name="state.q" valueReference="185" description="Pitch rate (body), rad/s" causality="local" variability="continuous" initial="calculated" unit="rad/s" nominal="1.0"/>
    <Float64 name="state.r" valueReference="186" description="Yaw rate (body), rad/s" causality="local" variability="continuous" initial="calculated" unit="rad/s" nominal="1.0"/>
    <Float64 name="state.thrust_1" valueReference="187" description="Delivered thrust of thruster 1 (the lag's state), N" causality="local" variability="continuous" initial="calculated" unit="N" nominal="14.71"/>
    <Float64 name="state.thrust_2" valueReference="188" description="Delivered thrust of thruster 2 (the lag's state), N" causality="local" variability="continuous" initial="calculated" unit="N" nominal="14.71"/>
    <Float64 name="state.thrust_3" valueReference="189" description="Delivered thrust of thruster 3 (the lag's state), N" causality="local" variability="continuous" initial="calculated" unit="N" nominal="14.71"/>
    <Float64 name="state.thrust_4" valueReference="190" description="Delivered thrust of thruster 4 (the lag's state), N" causality="local" variability="continuous" initial="calculated" unit="N" nominal="14.71"/>
    <Float64 name="state.thrust_5" valueReference="191" description="Delivered thrust of thruster 5 (the lag's state), N" causality="local" variability="continuous" initial="calculated" unit="N" nominal="14.71"/>
    <Float64 name="state.thrust_6" valueReference="192" description="Delivered thrust of thruster 6 (the lag's state), N" causality="local" variability="continuous" initial="calculated" unit="N" nominal="14.71"/>
    <Float64 name="der(state.x)" valueReference="193" description="Time derivative of state.x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="174"/>
    <Float64 name="der(state.y)" valueReference="194" description="Time derivative of state.y" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="175"/>
    <Float64 name="der(state.z)" valueReference="195" description="Time derivative of state.z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="176"/>
    <Float64 name="der(state.q_w)" valueReference="196" description="Time derivative of state.q_w" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="177"/>
    <Float64 name="der(state.q_x)" valueReference="197" description="Time derivative of state.q_x" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="178"/>
    <Float64 name="der(state.q_y)" valueReference="198" description="Time derivative of state.q_y" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="179"/>
    <Float64 name="der(state.q_z)" valueReference="199" description="Time derivative of state.q_z" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="180"/>
    <Float64 name="der(state.u)" valueReference="200" description="Time derivative of state.u" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="181"/>
    <Float64 name="der(state.v)" valueReference="201" description="Time derivative of state.v" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="182"/>
    <Float64 name="der(state.w)" valueReference="202" description="Time derivative of state.w" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="183"/>
    <Float64 name="der(state.p)" valueReference="203" description="Time derivative of state.p" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="184"/>
    <Float64 name="der(state.q)" valueReference="204" description="Time derivative of state.q" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="185"/>
    <Float64 name="der(state.r)" valueReference="205" description="Time derivative of state.r" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="186"/>
    <Float64 name="der(state.thrust_1)" valueReference="206" description="Time derivative of state.thrust_1" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="187"/>
    <Float64 name="der(state.thrust_2)" valueReference="207" description="Time derivative of state.thrust_2" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="188"/>
    <Float64 name="der(state.thrust_3)" valueReference="208" description="Time derivative of state.thrust_3" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="189"/>
    <Float64 name="der(state.thrust_4)" valueReference="209" description="Time derivative of state.thrust_4" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="190"/>
    <Float64 name="der(state.thrust_5)" valueReference="210" description="Time derivative of state.thrust_5" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="191"/>
    <Float64 name="der(state.thrust_6)" valueReference="211" description="Time derivative of state.thrust_6" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="192"/>
    <Float64 name="time" valueReference="212" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="11" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="12" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="13" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="14" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="15" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="16" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="17" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="18" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="19" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="20" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="21" dependencies="174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <Output valueReference="22" dependencies="1 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="193" dependencies="177 178 179 180 181 182 183"/>
    <ContinuousStateDerivative valueReference="194" dependencies="177 178 179 180 181 182 183"/>
    <ContinuousStateDerivative valueReference="195" dependencies="177 178 179 180 181 182 183"/>
    <ContinuousStateDerivative valueReference="196" dependencies="177 178 179 180 184 185 186"/>
    <ContinuousStateDerivative valueReference="197" dependencies="177 178 179 180 184 185 186"/>
    <ContinuousStateDerivative valueReference="198" dependencies="177 178 179 180 184 185 186"/>
    <ContinuousStateDerivative valueReference="199" dependencies="177 178 179 180 184 185 186"/>
    <ContinuousStateDerivative valueReference="200" dependencies="7 8 9 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="201" dependencies="7 8 9 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="202" dependencies="7 8 9 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="203" dependencies="7 8 9 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="204" dependencies="7 8 9 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="205" dependencies="7 8 9 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192"/>
    <ContinuousStateDerivative valueReference="206" dependencies="1 187"/>
    <ContinuousStateDerivative valueReference="207" dependencies="1 188"/>
    <ContinuousStateDerivative valueReference="208" dependencies="1 189"/>
    <ContinuousStateDerivative valueReference="209" dependencies="1 190"/>
    <ContinuousStateDerivative valueReference="210" dependencies="1 191"/>
    <ContinuousStateDerivative valueReference="211" dependencies="1 192"/>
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
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
  </ModelStructure>
</fmiModelDescription>
