<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FirstOrder" instantiationToken="{3d01cb52-1d95-53c0-bab7-cbc3dcfee67f}" description="First-order lag y' = (k (u + u_sat) - y) / tau, exact per step; the test model of the FMI export layer" author="The Ciscrea FMU developers" version="0.1.0" copyright="The Ciscrea FMU developers" license="MIT OR Apache-2.0" generationTool="fmu-exporter 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="FirstOrder" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="FirstOrder" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" hasEventMode="false"/>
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
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" quantity="Time" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Progress and events of the model (initialization, sample instants)"/>
    <Category name="logStatusWarning" description="Why a call returned fmi2Warning (clamped inputs, slow sampling)"/>
    <Category name="logStatusError" description="Why a call returned fmi2Error (bad arguments or values, wrong state)"/>
    <Category name="logStatusFatal" description="Why a call returned fmi2Fatal (a bug in the model: a caught panic)"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logStep" description="Each step: time, input and output"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="u" valueReference="0" description="Input of the lag" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="k" valueReference="1" description="Static gain" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.0"/>
    <Float64 name="tau" valueReference="2" description="Time constant (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="1e-9" start="1.0"/>
    <Float64 name="gain_out" valueReference="3" description="Gain of y_out (tunable between steps)" causality="parameter" variability="tunable" initial="exact" start="1.0"/>
    <Float64 name="y" valueReference="4" description="Output of the lag (its state)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="u_sat" valueReference="5" description="Second input, saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous" min="-1.0" max="1.0" start="0.0"/>
    <Int32 name="steps" valueReference="6" description="Communication steps completed" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="trigger_panic" valueReference="7" description="Test hook: the model panics at fmi2DoStep and fmi2SetContinuousStates while this is true" causality="input" variability="discrete" start="false"/>
    <String name="label" valueReference="8" description="A free text (not used by the equations)" causality="parameter" variability="fixed" initial="exact">
      <Start value="FirstOrder"/>
    </String>
    <Float64 name="y_out" valueReference="9" description="gain_out * y" causality="output" variability="continuous" initial="calculated"/>
    <Int32 name="log_every" valueReference="10" description="logStep writes one line every log_every steps" causality="parameter" variability="tunable" initial="exact" min="1" max="1000000" start="1"/>
    <Float64 name="x" valueReference="11" description="State of the lag (equal to y)" causality="local" variability="continuous" initial="calculated" unit="1" nominal="1.0"/>
    <Float64 name="der(x)" valueReference="12" description="Time derivative of x" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="11"/>
    <Float64 name="time" valueReference="13" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="11"/>
    <Output valueReference="6" dependencies="11"/>
    <Output valueReference="9" dependencies="11"/>
    <ContinuousStateDerivative valueReference="12" dependencies="0 5 11"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
  </ModelStructure>
</fmiModelDescription>
