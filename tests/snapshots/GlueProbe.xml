<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="GlueProbe" guid="{5ece44c4-53b2-6627-ebcf-a12121b4fdfa}" description="Test fixture: x' = gain*u, misbehaving on command" author="leachate-robot project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI 2.0 exporter)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="GlueProbe" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logEvents" description="Events and informational messages"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logStatusPending" description="Calls that returned fmi2Pending"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="gain" valueReference="1" causality="parameter" variability="tunable">
      <Real min="-10" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="3" causality="input" variability="discrete">
      <Integer min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="4" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="steps" valueReference="5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="fail_time" valueReference="6" causality="parameter" variability="tunable">
      <Real start="0.5"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
