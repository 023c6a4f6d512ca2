<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SmrcController" instantiationToken="{12454cea-bef3-541c-a009-93c9940c35a4}" description="SMRC path-following controller for the Ciscrea AUV: PD tracking in the body frame, thrust allocation, sliding mode reference conditioning of the path speed; sampled at sample_period" author="The Ciscrea FMU developers" version="0.1.0" copyright="The Ciscrea FMU developers" license="MIT OR Apache-2.0" generationTool="fmu-exporter 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="SmrcController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="x" valueReference="0" description="North position in NED (eta_1)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="y" valueReference="1" description="East position in NED (eta_2)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="z" valueReference="2" description="Depth, NED down (eta_3)" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="phi" valueReference="3" description="Roll angle phi (zyx Euler, from the attitude quaternion)" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="theta" valueReference="4" description="Pitch angle theta (zyx Euler, from the attitude quaternion)" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="psi" valueReference="5" description="Yaw angle psi in (-pi, pi] (zyx Euler, from the attitude quaternion)" causality="input" variability="continuous" declaredType="Angle" start="0.0"/>
    <Float64 name="u" valueReference="6" description="Surge velocity, body frame (nu_1)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="v" valueReference="7" description="Sway velocity, body frame (nu_2)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="w" valueReference="8" description="Heave velocity, body frame (nu_3)" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="p" valueReference="9" description="Roll rate, body frame (nu_4)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="q" valueReference="10" description="Pitch rate, body frame (nu_5)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="r" valueReference="11" description="Yaw rate, body frame (nu_6)" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="thruster_cmd" valueReference="100" description="[1] Command of thruster 1, fraction of full thrust, in [-1, 1]; [2] Command of thruster 2, fraction of full thrust, in [-1, 1]; [3] Command of thruster 3, fraction of full thrust, in [-1, 1]; [4] Command of thruster 4, fraction of full thrust, in [-1, 1]; [5] Command of thruster 5, fraction of full thrust, in [-1, 1]; [6] Command of thruster 6, fraction of full thrust, in [-1, 1]" causality="output" variability="continuous" initial="calculated" unit="1" min="-1.0" max="1.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="lambda" valueReference="106" description="Path parameter lambda (arc length reached by the reference)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="lambda_dot" valueReference="107" description="Reference speed after conditioning" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_ref" valueReference="108" description="Reference north position p_d(lambda)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="y_ref" valueReference="109" description="Reference east position p_d(lambda)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_ref" valueReference="110" description="Reference depth p_d(lambda)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="psi_ref" valueReference="111" description="Reference heading psi_d(lambda)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="tracking_error" valueReference="112" description="||p_d(lambda) - p|| at the last sample" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="sigma" valueReference="113" description="The active constraint function sigma (&gt;= 0: constraints hold)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="path_length" valueReference="117" description="Length L of the path" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="smrc_active" valueReference="114" description="True while the switching signal w is non-zero" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="path_complete" valueReference="115" description="The reference reached the end and the vehicle is within e_max of it (latched)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="thrust_saturated" valueReference="116" description="Some thruster's demand exceeded full thrust at the last sample" causality="output" variability="discrete" initial="calculated"/>
    <String name="path" valueReference="200" description="The path: a name (benchmark, square, zigzag, lawnmower, dive), inline waypoints 'x y z; x y z; radius=0.3', or file:&lt;name&gt; in resources/ (grammar in the documentation)" causality="parameter" variability="fixed" initial="exact">
      <Start value="benchmark"/>
    </String>
    <Boolean name="smrc_enabled" valueReference="203" description="SMRC on; off gives the fixed-speed baseline (w = 0)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="thrust_margin_enabled" valueReference="214" description="Include sigma_u (thrust margin) in sigma" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="speed_nominal" valueReference="201" description="speed_nominal: the path speed where no constraint is active" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="1.0"/>
    <Float64 name="e_max" valueReference="202" description="e_max: bound of the position tracking error" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25"/>
    <Float64 name="filter_bandwidth" valueReference="204" description="gamma: bandwidth of the first-order filter on lambda_dot" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="1.0"/>
    <Float64 name="switch_amplitude" valueReference="205" description="W: amplitude of the switching signal w" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="2.0"/>
    <Float64 name="sigma_lead_time" valueReference="206" description="k_sigma: lead time in sigma_e = e_max - ||e|| - k_sigma d||e||/dt" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.5"/>
    <Float64 name="sample_period" valueReference="207" description="T_s: the controller's sample period (the vehicle's 10 Hz loop)" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.1"/>
    <Float64 name="kp_horizontal" valueReference="208" description="PD position gain, surge and sway" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="240.0"/>
    <Float64 name="kd_horizontal" valueReference="209" description="PD velocity gain, surge and sway" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="120.0"/>
    <Float64 name="kp_vertical" valueReference="210" description="PD position gain, heave" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="240.0"/>
    <Float64 name="kd_vertical" valueReference="211" description="PD velocity gain, heave" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="120.0"/>
    <Float64 name="kp_yaw" valueReference="212" description="PD heading gain" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" start="4.0"/>
    <Float64 name="kd_yaw" valueReference="213" description="PD heading-rate gain" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="2.0"/>
    <Float64 name="thrust_margin" valueReference="215" description="u_margin: sigma_u = u_margin - max_i |u_i| (used when thrust_margin_enabled)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.0"/>
    <Float64 name="preview_error_fraction" valueReference="217" description="k_e: the curvature preview's share of e_max for the PD's acceleration lag; the rest, (1 - k_e) e_max, is the overshoot allowed past the path's end (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.6"/>
    <Float64 name="preview_thrust_fraction" valueReference="218" description="k_u: the share of the layout's horizontal force at full thrust the curvature preview plans its braking with (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.5"/>
    <Float64 name="dead_zone_compensation" valueReference="216" description="Width of the plant dead zone the allocation compensates (0: off)" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.05"/>
    <Float64 name="time" valueReference="219" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
  </ModelStructure>
  <Annotations>
    <Annotation type="cosim-master">
      <Sampling periodVariable="sample_period"/>
    </Annotation>
  </Annotations>
</fmiModelDescription>
