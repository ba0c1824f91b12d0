<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydraulicCylinder" guid="{328ca1b6-ef00-c371-5e65-92ed606df2df}" description="Valve-controlled double-acting hydraulic cylinder with end stops" author="fmu-src tests" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI 2.0 exporter)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HydraulicCylinder" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logStatusPending" description="Calls that returned fmi2Pending"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="area" valueReference="1" description="Piston area" causality="parameter" variability="fixed">
      <Real unit="m2" min="1e-6" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="mass" valueReference="2" description="Moving mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.001" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="3" description="Viscous friction" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="4" description="Stroke" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.001" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bulk_modulus" valueReference="5" description="Oil bulk modulus" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1000000" start="1400000000"/>
    </ScalarVariable>
    <ScalarVariable name="volume" valueReference="6" description="Total oil volume of both chambers and lines" causality="parameter" variability="fixed">
      <Real unit="m3" min="1e-7" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="leakage" valueReference="7" description="Internal leakage coefficient" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" start="1e-12"/>
    </ScalarVariable>
    <ScalarVariable name="rated_flow" valueReference="8" description="Valve flow at full opening and the rated drop" causality="parameter" variability="fixed">
      <Real unit="m3/s" min="0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="rated_drop" valueReference="9" description="Rated pressure drop of the valve" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="3500000"/>
    </ScalarVariable>
    <ScalarVariable name="supply" valueReference="10" description="Supply pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="stop_stiffness" valueReference="11" description="End-stop stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" start="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="stop_damping" valueReference="12" description="End-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="13" description="Initial piston position" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="force_limit" valueReference="14" description="Largest net force (structural limit)" causality="parameter" variability="fixed">
      <Real unit="N" min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="substeps" valueReference="15" description="RK4 steps per communication step" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="end_stops" valueReference="16" description="Model the end stops" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="17" description="A name for the cylinder" causality="parameter" variability="fixed">
      <String start="cylinder"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="20" description="Valve opening" causality="input" variability="continuous">
      <Real min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext" valueReference="21" description="External load force against extension" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="30" description="Piston position" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="31" description="Piston velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_L" valueReference="32" description="Load pressure p_A − p_B" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="dp_L" valueReference="33" description="Rate of the load pressure" causality="output" variability="continuous">
      <Real unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="at_stop" valueReference="34" description="The piston is against an end stop" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="stop_hits" valueReference="35" description="End-stop contacts since the start" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
