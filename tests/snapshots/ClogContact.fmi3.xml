<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ClogContact" instantiationToken="{70d9742f-2c82-9f86-246a-c6a7450c16af}" description="Clog in a leachate-grid aperture as seen by the drill: spring-damper contact that breaks through at a force limit, then slides with friction" author="leachate-robot project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI exporter)" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="ClogContact" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="true" providesAdjointDerivatives="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="ClogContact" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="true" providesAdjointDerivatives="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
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
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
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
    <Category name="logContact" description="Contact events: first touch, breakthrough"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4294967040" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="x_clog" valueReference="1" description="Position of the clog face along X" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="2.756"/>
    <Float64 name="stiffness" valueReference="2" description="Contact stiffness of the intact clog" causality="parameter" variability="tunable" unit="N/m" displayUnit="N/mm" min="0.001" start="200000"/>
    <Float64 name="damping" valueReference="3" description="Contact damping of the intact clog" causality="parameter" variability="tunable" unit="N.s/m" min="0" start="500"/>
    <Float64 name="breakthrough_force" valueReference="4" description="Contact force at which the clog breaks" causality="parameter" variability="tunable" unit="N" min="1e-6" start="200"/>
    <Float64 name="friction_force" valueReference="5" description="Sliding friction after breakthrough" causality="parameter" variability="tunable" unit="N" min="0" start="20"/>
    <Float64 name="friction_velocity" valueReference="6" description="Velocity scale of the smoothed friction sign, tanh(v/v_s)" causality="parameter" variability="tunable" unit="m/s" displayUnit="mm/s" min="1e-9" start="0.001"/>
    <Float64 name="length" valueReference="7" description="Clog length along X; no force beyond it" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="1e-6" start="0.05"/>
    <String name="label" valueReference="8" description="Free text naming the clog (reported in log messages)" causality="parameter" variability="fixed"><Start value="clog"/></String>
    <Float64 name="impedance" valueReference="9" description="Characteristic impedance Z_c of the TLM port (0: no port; the force follows x_tip and v_tip)" causality="parameter" variability="fixed" unit="N.s/m" min="0" start="0"/>
    <Int32 name="round_trip" valueReference="13" description="TLM port: communication steps a wave takes robot → clog → robot in the master, 2 for Jacobi (fmpy's SSP simulator, libcosim), 1 for Gauss-Seidel; the clog's own spring is stiffened by the line's static compliance round_trip·h/(2·Z_c), so that line and clog in series have the stiffness k (0: no correction)" causality="parameter" variability="fixed" min="0" max="2" start="2"/>
    <Float64 name="tlm.c" valueReference="12" description="TLM port: the wave arriving from the robot's end of the line (the robot's tlm.wave)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="x_tip" valueReference="10" description="Drill-tip position along X (with the TLM port: read at initialisation only, as the line's start)" causality="input" variability="continuous" unit="m" displayUnit="mm" start="2.656"/>
    <Float64 name="v_tip" valueReference="11" description="Drill-tip velocity along X (not used with the TLM port)" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" start="0"/>
    <Float64 name="F_contact.x" valueReference="20" description="Force of the clog on the tool along X (negative: pushes the drill back); with the TLM port, at the line's end for the wave tlm.c" causality="output" variability="continuous" unit="N"/>
    <Float64 name="penetration" valueReference="21" description="Tip position past the clog face" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Boolean name="broken" valueReference="22" description="The clog has broken through" causality="output" variability="discrete"/>
    <Int32 name="breakthroughs" valueReference="23" description="Number of breakthroughs so far (0 or 1)" causality="output" variability="discrete"/>
    <Float64 name="breakthrough_time" valueReference="24" description="Time of the breakthrough (−1 before it)" causality="output" variability="discrete" unit="s"/>
    <Float64 name="tlm.wave" valueReference="26" description="TLM port: the wave sent back to the robot (its tlm.c), c − 2·Z_c·u with u the line end's mean velocity over the last step (0 at the start: the line at rest)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="tlm.Zc" valueReference="27" description="TLM port: the impedance, for the robot's tlm.Zc" causality="output" variability="continuous" unit="N.s/m"/>
    <Float64 name="x_end" valueReference="28" description="TLM port: the clog's end of the line, where the clog meets the tool (x_tip at the start)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="work" valueReference="29" description="Work done on the clog by the tool: without the port, the held force times v_tip·h per step; with it, exact at the line's end (the line's own energy is in its waves: docs/coupling.md)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="z.touch" valueReference="30" description="Event indicator: penetration δ (contact begins or ends at 0)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="z.end" valueReference="31" description="Event indicator: L − δ (the tip leaves the clog at 0)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="z.breakthrough" valueReference="32" description="Event indicator: F_b − |F| while intact (the clog breaks at 0), 1 N once broken" causality="local" variability="continuous" unit="N"/>
    <Float64 name="peak_force" valueReference="25" description="Largest contact force magnitude seen at a communication point (with the TLM port: at any instant; Model Exchange: at the host's completed steps and events)" causality="output" variability="continuous" unit="N"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies="10 11 12"/>
    <Output valueReference="21" dependencies="10"/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 9 10 11 12"/>
    <InitialUnknown valueReference="21" dependencies="1 10"/>
    <InitialUnknown valueReference="22" dependencies=""/>
    <InitialUnknown valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="24" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies=""/>
    <InitialUnknown valueReference="27" dependencies="9"/>
    <InitialUnknown valueReference="28" dependencies="10"/>
    <InitialUnknown valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 10 11"/>
    <EventIndicator valueReference="30"/>
    <EventIndicator valueReference="31"/>
    <EventIndicator valueReference="32"/>
  </ModelStructure>
</fmiModelDescription>
