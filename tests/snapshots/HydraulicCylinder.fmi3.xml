<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HydraulicCylinder" instantiationToken="{2aa6fae5-5c86-af9b-b2a5-bdc846497abb}" description="Valve-controlled double-acting hydraulic cylinder with end stops" author="fmu-src tests" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI exporter)" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="HydraulicCylinder" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="false" providesAdjointDerivatives="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="L" factor="1000"/>
      <DisplayUnit name="cm3" factor="1000000"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="L/(min.bar)" factor="6000000000"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informational messages"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4294967040" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="area" valueReference="1" description="Piston area" causality="parameter" variability="fixed" unit="m2" min="1e-6" start="0.002"/>
    <Float64 name="mass" valueReference="2" description="Moving mass" causality="parameter" variability="fixed" unit="kg" min="0.001" start="100"/>
    <Float64 name="damping" valueReference="3" description="Viscous friction" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="2000"/>
    <Float64 name="stroke" valueReference="4" description="Stroke" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.001" start="0.3"/>
    <Float64 name="bulk_modulus" valueReference="5" description="Oil bulk modulus" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1000000" start="1400000000"/>
    <Float64 name="volume" valueReference="6" description="Total oil volume of both chambers and lines" causality="parameter" variability="fixed" unit="m3" min="1e-7" start="0.001"/>
    <Float64 name="leakage" valueReference="7" description="Internal leakage coefficient" causality="parameter" variability="fixed" unit="m3/(s.Pa)" min="0" start="1e-12"/>
    <Float64 name="rated_flow" valueReference="8" description="Valve flow at full opening and the rated drop" causality="parameter" variability="fixed" unit="m3/s" min="0" start="0.0001"/>
    <Float64 name="rated_drop" valueReference="9" description="Rated pressure drop of the valve" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="3500000"/>
    <Float64 name="supply" valueReference="10" description="Supply pressure" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" start="21000000"/>
    <Float64 name="stop_stiffness" valueReference="11" description="End-stop stiffness" causality="parameter" variability="fixed" unit="N/m" min="0" start="100000000"/>
    <Float64 name="stop_damping" valueReference="12" description="End-stop damping" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="100000"/>
    <Float64 name="x0" valueReference="13" description="Initial piston position" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.1"/>
    <Float64 name="force_limit" valueReference="14" description="Largest net force (structural limit)" causality="parameter" variability="fixed" unit="N" min="1" start="1000000"/>
    <Int32 name="substeps" valueReference="15" description="RK4 steps per communication step" causality="parameter" variability="fixed" min="1" max="10000" start="20"/>
    <Boolean name="end_stops" valueReference="16" description="Model the end stops" causality="parameter" variability="fixed" start="true"/>
    <String name="label" valueReference="17" description="A name for the cylinder" causality="parameter" variability="fixed"><Start value="cylinder"/></String>
    <Float64 name="u" valueReference="20" description="Valve opening" causality="input" variability="continuous" min="-1" max="1" start="0"/>
    <Float64 name="F_ext" valueReference="21" description="External load force against extension" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x" valueReference="30" description="Piston position" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="v" valueReference="31" description="Piston velocity" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="p_L" valueReference="32" description="Load pressure p_A − p_B" causality="output" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="dp_L" valueReference="33" description="Rate of the load pressure" causality="output" variability="continuous" unit="Pa/s"/>
    <Boolean name="at_stop" valueReference="34" description="The piston is against an end stop" causality="output" variability="discrete"/>
    <Int32 name="stop_hits" valueReference="35" description="End-stop contacts since the start" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
  </ModelStructure>
</fmiModelDescription>
