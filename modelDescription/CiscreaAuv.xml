<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CiscreaAuv" guid="{80a8878e-6661-565d-9a79-a9d0f80228db}" description="Ciscrea AUV: 6-DOF Fossen model (paper eqs. 1-7) with thruster saturation, dead zone and lag and an ocean current; internal RK4" author="The Ciscrea FMU developers" version="0.1.0" copyright="The Ciscrea FMU developers" license="MIT OR Apache-2.0" generationTool="fmu-exporter 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CiscreaAuv" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="CiscreaAuv" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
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
    <ScalarVariable name="thruster_cmd[1]" valueReference="1" description="Command of thruster 1 (front starboard), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_cmd[2]" valueReference="2" description="Command of thruster 2 (front port), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_cmd[3]" valueReference="3" description="Command of thruster 3 (rear starboard), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_cmd[4]" valueReference="4" description="Command of thruster 4 (rear port), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_cmd[5]" valueReference="5" description="Command of thruster 5 (starboard vertical), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_cmd[6]" valueReference="6" description="Command of thruster 6 (port vertical), fraction of full thrust; saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_north" valueReference="7" description="Ocean current towards north, NED, irrotational and uniform (tau_env)" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_east" valueReference="8" description="Ocean current towards east, NED, irrotational and uniform (tau_env)" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_down" valueReference="9" description="Ocean current towards down, NED, irrotational and uniform (tau_env)" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="North position in NED (eta_1)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="East position in NED (eta_2)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="12" description="Depth, NED down (eta_3)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="13" description="Roll angle phi (zyx Euler, from the attitude quaternion)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="14" description="Pitch angle theta (zyx Euler, from the attitude quaternion)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="15" description="Yaw angle psi in (-pi, pi] (zyx Euler, from the attitude quaternion)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="16" description="Surge velocity, body frame (nu_1)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="17" description="Sway velocity, body frame (nu_2)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="18" description="Heave velocity, body frame (nu_3)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="19" description="Roll rate, body frame (nu_4)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="20" description="Pitch rate, body frame (nu_5)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="21" description="Yaw rate, body frame (nu_6)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[1]" valueReference="22" description="Thrust delivered by thruster 1 (front starboard), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[2]" valueReference="23" description="Thrust delivered by thruster 2 (front port), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[3]" valueReference="24" description="Thrust delivered by thruster 3 (rear starboard), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[4]" valueReference="25" description="Thrust delivered by thruster 4 (rear port), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[5]" valueReference="26" description="Thrust delivered by thruster 5 (starboard vertical), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="thrust[6]" valueReference="27" description="Thrust delivered by thruster 6 (port vertical), after saturation, dead zone and lag" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="100" description="Rigid-body mass m (M_RB, eq. 2) [paper: Table 1: weight in air 15.56 kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="15.56"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="101" description="Gravitational acceleration g (W = m g, eq. 4) [assumed: standard gravity, rounded]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="buoyancy" valueReference="102" description="Buoyancy B = rho g vol (eq. 4); B &lt; m g sinks [derived: B = W = m g: neutral vehicle (paper: CB and CG together)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="152.64360000000002"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_xx" valueReference="103" description="Moment of inertia Ixx about the body origin (M_RB, eq. 2) [derived: uniform box of Table 1's mass and size (0.525 x 0.406 x 0.395 m): I = m/12 (b^2 + c^2)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.416"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_yy" valueReference="104" description="Moment of inertia Iyy about the body origin (M_RB, eq. 2) [derived: uniform box of Table 1's mass and size (0.525 x 0.406 x 0.395 m): I = m/12 (b^2 + c^2)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_zz" valueReference="105" description="Moment of inertia Izz about the body origin (M_RB, eq. 2) [derived: uniform box of Table 1's mass and size (0.525 x 0.406 x 0.395 m): I = m/12 (b^2 + c^2)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.571"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_u" valueReference="106" description="Added mass in surge, -X_udot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="8.0"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_v" valueReference="107" description="Added mass in sway, -Y_vdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_w" valueReference="108" description="Added mass in heave, -Z_wdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_p" valueReference="109" description="Added inertia in roll, -K_pdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_q" valueReference="110" description="Added inertia in pitch, -M_qdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="added_mass_r" valueReference="111" description="Added inertia in yaw, -N_rdot (M_A, eq. 3) [assumed: no data (Yang et al. 2015b not available): order of magnitude for a box-like open frame]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="damping_linear_u" valueReference="112" description="Linear damping in surge (D_L, eq. 6) [derived: 20 % (linear) / 80 % (quadratic) of the four horizontal thrusters' full surge force 41.6 N at Table 1's top speed 2 kn = 1.029 m/s: D_L = 0.2 F/u, D_N = 0.8 F/u^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="8.09"/>
    </ScalarVariable>
    <ScalarVariable name="damping_linear_v" valueReference="113" description="Linear damping in sway (D_L, eq. 6) [derived: 20 % / 80 % of the full sway force 41.6 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/v, D_N = 0.8 F/v^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="16.18"/>
    </ScalarVariable>
    <ScalarVariable name="damping_linear_w" valueReference="114" description="Linear damping in heave (D_L, eq. 6) [derived: 20 % / 80 % of the two vertical thrusters' 29.4 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/w, D_N = 0.8 F/w^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="11.44"/>
    </ScalarVariable>
    <ScalarVariable name="damping_linear_p" valueReference="115" description="Linear damping in roll (D_L, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" start="1.94"/>
    </ScalarVariable>
    <ScalarVariable name="damping_linear_q" valueReference="116" description="Linear damping in pitch (D_L, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" start="1.94"/>
    </ScalarVariable>
    <ScalarVariable name="damping_linear_r" valueReference="117" description="Linear damping in yaw (D_L, eq. 6) [derived: 20 % / 80 % of the full yaw moment 14.6 N m at an assumed top yaw rate of 1.5 rad/s: D_L = 0.2 N/r, D_N = 0.8 N/r^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" start="1.94"/>
    </ScalarVariable>
    <ScalarVariable name="damping_quadratic_u" valueReference="118" description="Quadratic damping in surge (D_N, eq. 6) [derived: 20 % (linear) / 80 % (quadratic) of the four horizontal thrusters' full surge force 41.6 N at Table 1's top speed 2 kn = 1.029 m/s: D_L = 0.2 F/u, D_N = 0.8 F/u^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" start="31.44"/>
    </ScalarVariable>
    <ScalarVariable name="damping_quadratic_v" valueReference="119" description="Quadratic damping in sway (D_N, eq. 6) [derived: 20 % / 80 % of the full sway force 41.6 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/v, D_N = 0.8 F/v^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" start="125.77"/>
    </ScalarVariable>
    <ScalarVariable name="damping_quadratic_w" valueReference="120" description="Quadratic damping in heave (D_N, eq. 6) [derived: 20 % / 80 % of the two vertical thrusters' 29.4 N at Table 1's 1 kn = 0.5144 m/s: D_L = 0.2 F/w, D_N = 0.8 F/w^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" start="88.93"/>
    </ScalarVariable>
    <ScalarVariable name="damping_quadratic_p" valueReference="121" description="Quadratic damping in roll (D_N, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" min="0.0" start="5.18"/>
    </ScalarVariable>
    <ScalarVariable name="damping_quadratic_q" valueReference="122" description="Quadratic damping in pitch (D_N, eq. 6) [assumed: not actuated, no data: taken equal to yaw]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" min="0.0" start="5.18"/>
    </ScalarVariable>
    <ScalarVariable name="damping_quadratic_r" valueReference="123" description="Quadratic damping in yaw (D_N, eq. 6) [derived: 20 % / 80 % of the full yaw moment 14.6 N m at an assumed top yaw rate of 1.5 rad/s: D_L = 0.2 N/r, D_N = 0.8 N/r^2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" min="0.0" start="5.18"/>
    </ScalarVariable>
    <ScalarVariable name="bg_x" valueReference="124" description="BG_x: CG relative to CB, forward (eq. 4) [paper: CB and CG together at the geometric centre]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bg_y" valueReference="125" description="BG_y: CG relative to CB, starboard (eq. 4) [paper: CB and CG together at the geometric centre]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bg_z" valueReference="126" description="BG_z: CG relative to CB, down; &gt; 0 is stable in roll and pitch (eq. 4) [paper: CB and CG together at the geometric centre]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_max" valueReference="127" description="Maximum thrust of each thruster, the same forward and reverse [assumed: 1.5 kgf, SeaBotix BTD150 class thruster]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="dead_zone" valueReference="128" description="Thruster dead zone d: |command| &lt;= d gives no thrust, above it T_max sign(c) (|c| - d) / (1 - d) [assumed: typical of small thrusters; 0 is ideal]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="0.99" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_time_constant" valueReference="129" description="Time constant of the thrusters' first-order lag (0: thrust follows the command instantly) [assumed: small-thruster spin-up, about 0.1 s; 0 is ideal]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="130" description="Fixed internal step of the RK4 integrator; communication steps are split into sub-steps of this size [derived: convergence study of the RK4 sub-steps: error &lt;&lt; 1 mm at 10 ms]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="coriolis_enabled" valueReference="131" description="Include the Coriolis-centripetal terms C_RB(nu) nu and C_A(nu_r) nu_r (eq. 2, 3) [paper: C_RB and C_A neglected at low speed, C(nu) = 0]" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_x[1]" valueReference="132" description="Thruster 1: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_y[1]" valueReference="133" description="Thruster 1: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_z[1]" valueReference="134" description="Thruster 1: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_heading[1]" valueReference="135" description="Thruster 1: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_pitch[1]" valueReference="136" description="Thruster 1: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_x[2]" valueReference="137" description="Thruster 2: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_y[2]" valueReference="138" description="Thruster 2: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_z[2]" valueReference="139" description="Thruster 2: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_heading[2]" valueReference="140" description="Thruster 2: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_pitch[2]" valueReference="141" description="Thruster 2: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_x[3]" valueReference="142" description="Thruster 3: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_y[3]" valueReference="143" description="Thruster 3: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_z[3]" valueReference="144" description="Thruster 3: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_heading[3]" valueReference="145" description="Thruster 3: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_pitch[3]" valueReference="146" description="Thruster 3: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_x[4]" valueReference="147" description="Thruster 4: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_y[4]" valueReference="148" description="Thruster 4: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_z[4]" valueReference="149" description="Thruster 4: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_heading[4]" valueReference="150" description="Thruster 4: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_pitch[4]" valueReference="151" description="Thruster 4: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_x[5]" valueReference="152" description="Thruster 5: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_y[5]" valueReference="153" description="Thruster 5: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_z[5]" valueReference="154" description="Thruster 5: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_heading[5]" valueReference="155" description="Thruster 5: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_pitch[5]" valueReference="156" description="Thruster 5: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_x[6]" valueReference="157" description="Thruster 6: x of its position in the body frame (forward) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_y[6]" valueReference="158" description="Thruster 6: y of its position in the body frame (starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_z[6]" valueReference="159" description="Thruster 6: z of its position in the body frame (down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_heading[6]" valueReference="160" description="Thruster 6: heading of its axis in the body x-y plane (positive towards starboard) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="thruster_pitch[6]" valueReference="161" description="Thruster 6: pitch of its axis (positive up; -pi/2 points along body +z, down) [assumed: assumed vectored layout, the paper gives none (horizontal at (+-0.20, +-0.15, 0) m, axes at +-45 deg; vertical at (0, +-0.15, 0) m along +z)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="162" description="Initial north position x(0), NED [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="163" description="Initial east position y(0), NED [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="164" description="Initial depth z(0), NED (down) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi0" valueReference="165" description="Initial roll phi(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="166" description="Initial pitch theta(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi0" valueReference="167" description="Initial yaw psi(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u0" valueReference="168" description="Initial surge velocity u(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="169" description="Initial sway velocity v(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w0" valueReference="170" description="Initial heave velocity w(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0" valueReference="171" description="Initial roll rate p(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q0" valueReference="172" description="Initial pitch rate q(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r0" valueReference="173" description="Initial yaw rate r(0) [assumed: start at rest at the NED origin, level, heading north]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.x" valueReference="174" description="Position north (NED), m" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.y" valueReference="175" description="Position east (NED), m" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.z" valueReference="176" description="Position down (NED), m" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q_w" valueReference="177" description="Attitude quaternion body -&gt; NED, scalar part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q_x" valueReference="178" description="Attitude quaternion body -&gt; NED, x of the vector part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q_y" valueReference="179" description="Attitude quaternion body -&gt; NED, y of the vector part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q_z" valueReference="180" description="Attitude quaternion body -&gt; NED, z of the vector part" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.u" valueReference="181" description="Surge velocity (body), m/s" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.v" valueReference="182" description="Sway velocity (body), m/s" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.w" valueReference="183" description="Heave velocity (body), m/s" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.p" valueReference="184" description="Roll rate (body), rad/s" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.q" valueReference="185" description="Pitch rate (body), rad/s" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.r" valueReference="186" description="Yaw rate (body), rad/s" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="state.thrust_1" valueReference="187" description="Delivered thrust of thruster 1 (the lag's state), N" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="state.thrust_2" valueReference="188" description="Delivered thrust of thruster 2 (the lag's state), N" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="state.thrust_3" valueReference="189" description="Delivered thrust of thruster 3 (the lag's state), N" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="state.thrust_4" valueReference="190" description="Delivered thrust of thruster 4 (the lag's state), N" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="state.thrust_5" valueReference="191" description="Delivered thrust of thruster 5 (the lag's state), N" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="state.thrust_6" valueReference="192" description="Delivered thrust of thruster 6 (the lag's state), N" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="14.71"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x)" valueReference="193" description="Time derivative of state.x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.y)" valueReference="194" description="Time derivative of state.y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.z)" valueReference="195" description="Time derivative of state.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q_w)" valueReference="196" description="Time derivative of state.q_w" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="105"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q_x)" valueReference="197" description="Time derivative of state.q_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="106"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q_y)" valueReference="198" description="Time derivative of state.q_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="107"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q_z)" valueReference="199" description="Time derivative of state.q_z" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="108"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.u)" valueReference="200" description="Time derivative of state.u" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="109"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.v)" valueReference="201" description="Time derivative of state.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="110"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.w)" valueReference="202" description="Time derivative of state.w" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.p)" valueReference="203" description="Time derivative of state.p" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.q)" valueReference="204" description="Time derivative of state.q" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="113"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.r)" valueReference="205" description="Time derivative of state.r" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="114"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thrust_1)" valueReference="206" description="Time derivative of state.thrust_1" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thrust_2)" valueReference="207" description="Time derivative of state.thrust_2" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="116"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thrust_3)" valueReference="208" description="Time derivative of state.thrust_3" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="117"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thrust_4)" valueReference="209" description="Time derivative of state.thrust_4" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="118"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thrust_5)" valueReference="210" description="Time derivative of state.thrust_5" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.thrust_6)" valueReference="211" description="Time derivative of state.thrust_6" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="120"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="11" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="12" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="13" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="14" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="15" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="16" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="17" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="18" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="19" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="20" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="21" dependencies="102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="22" dependencies="1 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="23" dependencies="2 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="24" dependencies="3 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="25" dependencies="4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="26" dependencies="5 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="27" dependencies="6 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
    </Outputs>
    <Derivatives>
      <Unknown index="121" dependencies="105 106 107 108 109 110 111"/>
      <Unknown index="122" dependencies="105 106 107 108 109 110 111"/>
      <Unknown index="123" dependencies="105 106 107 108 109 110 111"/>
      <Unknown index="124" dependencies="105 106 107 108 112 113 114"/>
      <Unknown index="125" dependencies="105 106 107 108 112 113 114"/>
      <Unknown index="126" dependencies="105 106 107 108 112 113 114"/>
      <Unknown index="127" dependencies="105 106 107 108 112 113 114"/>
      <Unknown index="128" dependencies="7 8 9 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="129" dependencies="7 8 9 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="130" dependencies="7 8 9 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="131" dependencies="7 8 9 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="132" dependencies="7 8 9 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="133" dependencies="7 8 9 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120"/>
      <Unknown index="134" dependencies="1 115"/>
      <Unknown index="135" dependencies="2 116"/>
      <Unknown index="136" dependencies="3 117"/>
      <Unknown index="137" dependencies="4 118"/>
      <Unknown index="138" dependencies="5 119"/>
      <Unknown index="139" dependencies="6 120"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
