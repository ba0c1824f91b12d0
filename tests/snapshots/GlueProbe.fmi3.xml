<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="GlueProbe" instantiationToken="{1e685c1f-1e1c-534c-7952-917510967313}" description="Test fixture: x' = gain*u, misbehaving on command" author="leachate-robot project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI exporter)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="GlueProbe" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="false" providesAdjointDerivatives="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <LogCategories>
    <Category name="logEvents" description="Events and informational messages"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4294967040" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="gain" valueReference="1" causality="parameter" variability="tunable" min="-10" max="10" start="1"/>
    <Float64 name="u" valueReference="2" causality="input" variability="continuous" intermediateUpdate="true" start="1"/>
    <Int32 name="mode" valueReference="3" causality="input" variability="discrete" min="0" max="6" start="0"/>
    <Float64 name="x" valueReference="4" causality="output" variability="continuous" intermediateUpdate="true"/>
    <Int32 name="steps" valueReference="5" causality="output" variability="discrete"/>
    <Float64 name="fail_time" valueReference="6" causality="parameter" variability="tunable" start="0.5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
