<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FirstOrder" guid="{3d01cb52-1d95-53c0-bab7-cbc3dcfee67f}" description="First-order lag y' = (k (u + u_sat) - y) / tau, exact per step; the test model of the FMI export layer" author="The Ciscrea FMU developers" version="0.1.0" copyright="The Ciscrea FMU developers" license="MIT OR Apache-2.0" generationTool="fmu-exporter 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FirstOrder" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="FirstOrder" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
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
    <ScalarVariable name="u" valueReference="0" description="Input of the lag" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="1" description="Static gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau" valueReference="2" description="Time constant (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" min="1e-9" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gain_out" valueReference="3" description="Gain of y_out (tunable between steps)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="4" description="Output of the lag (its state)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="u_sat" valueReference="5" description="Second input, saturating: values outside [-1, 1] are clamped with a warning" causality="input" variability="continuous">
      <Real min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="steps" valueReference="6" description="Communication steps completed" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="trigger_panic" valueReference="7" description="Test hook: the model panics at fmi2DoStep and fmi2SetContinuousStates while this is true" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="8" description="A free text (not used by the equations)" causality="parameter" variability="fixed" initial="exact">
      <String start="FirstOrder"/>
    </ScalarVariable>
    <ScalarVariable name="y_out" valueReference="9" description="gain_out * y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="log_every" valueReference="10" description="logStep writes one line every log_every steps" causality="parameter" variability="tunable" initial="exact">
      <Integer min="1" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="11" description="State of the lag (equal to y)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="12" description="Time derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="12"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="12"/>
      <Unknown index="7" dependencies="12"/>
      <Unknown index="10" dependencies="12"/>
    </Outputs>
    <Derivatives>
      <Unknown index="13" dependencies="1 6 12"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="7"/>
      <Unknown index="10"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
