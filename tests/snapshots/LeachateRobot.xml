<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LeachateRobot" guid="{0df3fd36-6a46-363e-dac6-e53af0bcc7cb}" description="Hydraulically driven, compliant 5-DOF leachate-grid cleaning robot with feedforward gravity compensation (controller + plant)" author="leachate-robot project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI 2.0 exporter)" variableNamingConvention="structured" numberOfEventIndicators="15">
  <ModelExchange modelIdentifier="LeachateRobot" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="LeachateRobot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Unit name="m3/rad">
      <BaseUnit m="3" rad="-1"/>
      <DisplayUnit name="cm3/rev" factor="6283185.307179586"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="L/(min.bar)" factor="6000000000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
      <DisplayUnit name="N.m/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="s/rad">
      <BaseUnit s="1" rad="-1"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Energy">
      <Real quantity="Energy" unit="J" displayUnit="kJ"/>
    </SimpleType>
    <SimpleType name="Fraction">
      <Real quantity="Fraction" unit="1" displayUnit="%"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m" displayUnit="mm"/>
    </SimpleType>
    <SimpleType name="Pressure">
      <Real quantity="Pressure" unit="Pa" displayUnit="MPa"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m" displayUnit="kN.m"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informational messages"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logStatusPending" description="Calls that returned fmi2Pending"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
    <Category name="logController" description="Controller events: targets out of reach, holds, calibration"/>
    <Category name="logSolver" description="Integrator statistics of every doStep: steps, rejections, step sizes, Jacobians, factorisations"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="compensation" valueReference="1" description="Gravity compensator: 0 off, 1 paper (J2+J3, lumped model), 2 full (all joints), 3 full + tool-force feedforward" causality="parameter" variability="tunable">
      <Integer min="0" max="3" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="hydraulics" valueReference="2" description="Hydraulic actuators; false: the motor side follows the command exactly (the paper's ideal actuators)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory" valueReference="3" description="Command source: 0 external joint targets q_target, 1 external TCP target tcp_target, 2 the paper's line B→C" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="calibration" valueReference="4" description="Teach-in calibration at pose A (2756, 150, 389) mm before the run" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="comp.stiffness_scale" valueReference="5" description="Compensator's belief of the joint stiffnesses relative to the truth" causality="parameter" variability="tunable">
      <Real min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.mass_scale" valueReference="6" description="Compensator's belief of the masses relative to the truth" causality="parameter" variability="tunable">
      <Real min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.length_scale" valueReference="7" description="Compensator's belief of the lengths (lever arms) relative to the truth" causality="parameter" variability="tunable">
      <Real min="0.1" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.lash_scale" valueReference="60" description="Compensator's belief of the reducers' backlash relative to the truth (0: it ignores the backlash, as the paper's does; 1: it adds half the play in the direction of each joint's gravity torque)" causality="parameter" variability="tunable">
      <Real min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="comp.stiffness[1]" valueReference="1190" description="Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="comp.stiffness[2]" valueReference="1290" description="Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="comp.stiffness[3]" valueReference="1390" description="Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="comp.stiffness[4]" valueReference="1490" description="Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="comp.stiffness[5]" valueReference="1590" description="Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="comp.lash[1]" valueReference="1191" description="Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.lash[2]" valueReference="1291" description="Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.lash[3]" valueReference="1391" description="Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.lash[4]" valueReference="1491" description="Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="comp.lash[5]" valueReference="1591" description="Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="traj.ripple_amplitude" valueReference="8" description="Scenario A: velocity ripple amplitude A added to the ripple joint, ω + A·sin(2πft)" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="traj.ripple_frequency" valueReference="9" description="Scenario A: ripple frequency f" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="traj.ripple_joint" valueReference="10" description="The joint that carries the ripple" causality="parameter" variability="fixed">
      <Integer min="1" max="5" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="traj.ramp_time" valueReference="11" description="Raised-cosine velocity ramp at each end of the line (the line still takes traj.duration)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="20" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="traj.duration" valueReference="12" description="Time to travel B→C" causality="parameter" variability="fixed">
      <Real unit="s" min="0.1" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="traj.start.x" valueReference="13" description="Start B of the line" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="2.656"/>
    </ScalarVariable>
    <ScalarVariable name="traj.start.y" valueReference="14" description="Start B of the line" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="traj.start.z" valueReference="15" description="Start B of the line" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.389"/>
    </ScalarVariable>
    <ScalarVariable name="traj.end.x" valueReference="16" description="End C of the line" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="2.856"/>
    </ScalarVariable>
    <ScalarVariable name="traj.end.y" valueReference="17" description="End C of the line" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="traj.end.z" valueReference="18" description="End C of the line" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.389"/>
    </ScalarVariable>
    <ScalarVariable name="preset" valueReference="38" description="Values of the effect parameters left negative: 0 paper (no motor or joint friction beyond the reducers' efficiency, no backlash, no underlap, ideal encoder, exact deadband belief), 1 realistic (every effect at its documented value)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="oil_temperature" valueReference="39" description="Oil temperature, held by the power unit's cooler: sets the viscosity (leakage, motor viscous friction) and the bulk modulus from their values at 40 °C" causality="parameter" variability="fixed">
      <Real unit="K" displayUnit="degC" min="253.15" max="373.15" start="313.15"/>
    </ScalarVariable>
    <ScalarVariable name="calibration.residual.x" valueReference="22" description="TCP error the teach-in at A leaves (0: perfect calibration)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-0.01" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="calibration.residual.y" valueReference="23" description="TCP error the teach-in at A leaves (0: perfect calibration)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-0.01" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="calibration.residual.z" valueReference="24" description="TCP error the teach-in at A leaves (0: perfect calibration)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-0.01" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="19" description="Largest internal step of the integrator; 0 = 1 s or the communication step if longer (outputs inside a step are its cubic interpolant, which over longer steps at rest strays from the state; the error control decides below it)" causality="parameter" variability="tunable">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="25" description="Relative tolerance of the integrator (1e-12 at the least); 0 = the host's fmi2SetupExperiment tolerance, or the DefaultExperiment's 1e-6 when the host defines none" causality="parameter" variability="tunable">
      <Real min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_angle" valueReference="26" description="Absolute tolerance of the link and motor angles (and of the servo integrators, in rad·s)" causality="parameter" variability="tunable">
      <Real unit="rad" min="1e-15" max="1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_rate" valueReference="27" description="Absolute tolerance of the link and motor angular rates" causality="parameter" variability="tunable">
      <Real unit="rad/s" min="1e-15" max="1" start="1e-7"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_pressure" valueReference="28" description="Absolute tolerance of the load pressures" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="MPa" min="1e-6" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_spool" valueReference="29" description="Absolute tolerance of the spool positions (fraction of full opening)" causality="parameter" variability="tunable">
      <Real min="1e-15" max="1" start="1e-7"/>
    </ScalarVariable>
    <ScalarVariable name="solver.energy_scale" valueReference="37" description="Energy below which the energy integrals (the `energy.*` outputs) are error-controlled in absolute terms: their absolute tolerance is the relative tolerance times this" causality="parameter" variability="tunable">
      <Real unit="J" min="1e-6" max="1000000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="solver.interpolate" valueReference="36" description="Let internal steps run past communication points while the inputs stay the same and interpolate the values there (cubic Hermite); false: every doStep ends an internal step" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="35" description="Integration method: 0 ROS34PW2 (L-stable Rosenbrock-W, order 3 with embedded order 2), 1 ROS2 (order 2 with embedded order 1)" causality="parameter" variability="tunable">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error.sample_period" valueReference="425" description="tcp_error_max also takes |tcp_error| at the instants k·sample_period inside every doStep, from the integrator's dense output, so that it does not depend on the host's communication step; 0 = at communication points only" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="robot.gravity" valueReference="20" description="Gravitational acceleration along −Z" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" max="30" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="robot.stiffness_temp_coeff" valueReference="21" description="Relative joint-stiffness change per kelvin from 20 °C" causality="parameter" variability="fixed">
      <Real unit="1/K" min="-0.01" max="0.01" start="-0.00125"/>
    </ScalarVariable>
    <ScalarVariable name="robot.a1" valueReference="30" description="J2 axis forward of the J1 axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="robot.h1" valueReference="31" description="J2 axis above the J1 foot" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="robot.L2" valueReference="32" description="Link 2, J2 → J3" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.001" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="robot.L3" valueReference="33" description="Link 3, J3 → wrist centre" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.001" start="1.65"/>
    </ScalarVariable>
    <ScalarVariable name="robot.L5" valueReference="34" description="Wrist centre → TCP along the drill" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.001" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].stiffness" valueReference="1100" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].min" valueReference="1102" description="Lower joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-2.9670597283903604"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].max" valueReference="1103" description="Upper joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.9670597283903604"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].stop_stiffness" valueReference="1104" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].stop_damping" valueReference="1105" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed">
      <Real unit="s/rad" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].armature" valueReference="1106" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].stiffness" valueReference="1200" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].min" valueReference="1202" description="Lower joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].max" valueReference="1203" description="Upper joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.7453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].stop_stiffness" valueReference="1204" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].stop_damping" valueReference="1205" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed">
      <Real unit="s/rad" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].armature" valueReference="1206" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].stiffness" valueReference="1300" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="1200000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].min" valueReference="1302" description="Lower joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].max" valueReference="1303" description="Upper joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].stop_stiffness" valueReference="1304" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="1200000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].stop_damping" valueReference="1305" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed">
      <Real unit="s/rad" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].armature" valueReference="1306" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].stiffness" valueReference="1400" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].min" valueReference="1402" description="Lower joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].max" valueReference="1403" description="Upper joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].stop_stiffness" valueReference="1404" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].stop_damping" valueReference="1405" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed">
      <Real unit="s/rad" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].armature" valueReference="1406" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].stiffness" valueReference="1500" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="111000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].min" valueReference="1502" description="Lower joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].max" valueReference="1503" description="Upper joint limit" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.356194490192345"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].stop_stiffness" valueReference="1504" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" displayUnit="N.m/deg" min="1" start="111000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].stop_damping" valueReference="1505" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed">
      <Real unit="s/rad" min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].armature" valueReference="1506" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" start="0.016"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].damping" valueReference="1101" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].damping" valueReference="1201" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].damping" valueReference="1301" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="700"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].damping" valueReference="1401" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].damping" valueReference="1501" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].friction" valueReference="1107" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].friction" valueReference="1207" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].friction" valueReference="1307" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].friction" valueReference="1407" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].friction" valueReference="1507" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].stiction" valueReference="1108" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].stiction" valueReference="1208" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].stiction" valueReference="1308" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].stiction" valueReference="1408" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].stiction" valueReference="1508" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].lash" valueReference="1109" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].lash" valueReference="1209" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].lash" valueReference="1309" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].lash" valueReference="1409" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="joint[5].lash" valueReference="1509" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].tau_v" valueReference="1110" description="Spool time constant" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].deadband" valueReference="1111" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].Q_N" valueReference="1112" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" min="1e-9" start="0.0001666666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].dp_N" valueReference="1113" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].p_tank" valueReference="1122" description="Tank pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].V_t" valueReference="1114" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="L" min="1e-9" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].beta" valueReference="1115" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].C_tm" valueReference="1116" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" start="5e-13"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].D_m" valueReference="1117" description="Motor displacement" causality="parameter" variability="fixed">
      <Real unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="5.09295817894065e-6"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].J_m" valueReference="1118" description="Motor inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].b_m" valueReference="1119" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].N" valueReference="1120" description="Reducer ratio" causality="parameter" variability="fixed">
      <Real min="0.001" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].eta" valueReference="1121" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.001" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].p_relief" valueReference="1123" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].dp_relief" valueReference="1124" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].dp_makeup" valueReference="1125" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].omega_s" valueReference="1126" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].tau_coulomb" valueReference="1160" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].tau_stiction" valueReference="1161" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].omega_stribeck" valueReference="1162" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].omega_stick" valueReference="1165" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].seal_friction" valueReference="1163" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[1].underlap" valueReference="1164" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].tau_v" valueReference="1210" description="Spool time constant" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].deadband" valueReference="1211" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].Q_N" valueReference="1212" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" min="1e-9" start="0.0001666666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].dp_N" valueReference="1213" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].p_tank" valueReference="1222" description="Tank pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].V_t" valueReference="1214" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="L" min="1e-9" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].beta" valueReference="1215" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].C_tm" valueReference="1216" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" start="5e-13"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].D_m" valueReference="1217" description="Motor displacement" causality="parameter" variability="fixed">
      <Real unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="5.09295817894065e-6"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].J_m" valueReference="1218" description="Motor inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].b_m" valueReference="1219" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].N" valueReference="1220" description="Reducer ratio" causality="parameter" variability="fixed">
      <Real min="0.001" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].eta" valueReference="1221" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.001" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].p_relief" valueReference="1223" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].dp_relief" valueReference="1224" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].dp_makeup" valueReference="1225" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].omega_s" valueReference="1226" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].tau_coulomb" valueReference="1260" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].tau_stiction" valueReference="1261" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].omega_stribeck" valueReference="1262" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].omega_stick" valueReference="1265" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].seal_friction" valueReference="1263" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[2].underlap" valueReference="1264" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].tau_v" valueReference="1310" description="Spool time constant" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].deadband" valueReference="1311" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].Q_N" valueReference="1312" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" min="1e-9" start="8.333333333333334e-5"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].dp_N" valueReference="1313" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].p_tank" valueReference="1322" description="Tank pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].V_t" valueReference="1314" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="L" min="1e-9" start="0.0003"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].beta" valueReference="1315" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].C_tm" valueReference="1316" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" start="5e-13"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].D_m" valueReference="1317" description="Motor displacement" causality="parameter" variability="fixed">
      <Real unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="1.9894367886486917e-6"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].J_m" valueReference="1318" description="Motor inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].b_m" valueReference="1319" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].N" valueReference="1320" description="Reducer ratio" causality="parameter" variability="fixed">
      <Real min="0.001" start="80"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].eta" valueReference="1321" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.001" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].p_relief" valueReference="1323" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].dp_relief" valueReference="1324" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].dp_makeup" valueReference="1325" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].omega_s" valueReference="1326" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].tau_coulomb" valueReference="1360" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].tau_stiction" valueReference="1361" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].omega_stribeck" valueReference="1362" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].omega_stick" valueReference="1365" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].seal_friction" valueReference="1363" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[3].underlap" valueReference="1364" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].tau_v" valueReference="1410" description="Spool time constant" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].deadband" valueReference="1411" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].Q_N" valueReference="1412" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" min="1e-9" start="3.3333333333333335e-5"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].dp_N" valueReference="1413" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].p_tank" valueReference="1422" description="Tank pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].V_t" valueReference="1414" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="L" min="1e-9" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].beta" valueReference="1415" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].C_tm" valueReference="1416" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" start="5e-13"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].D_m" valueReference="1417" description="Motor displacement" causality="parameter" variability="fixed">
      <Real unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="6.366197723675813e-7"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].J_m" valueReference="1418" description="Motor inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].b_m" valueReference="1419" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].N" valueReference="1420" description="Reducer ratio" causality="parameter" variability="fixed">
      <Real min="0.001" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].eta" valueReference="1421" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.001" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].p_relief" valueReference="1423" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].dp_relief" valueReference="1424" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].dp_makeup" valueReference="1425" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].omega_s" valueReference="1426" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].tau_coulomb" valueReference="1460" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].tau_stiction" valueReference="1461" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].omega_stribeck" valueReference="1462" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].omega_stick" valueReference="1465" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].seal_friction" valueReference="1463" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[4].underlap" valueReference="1464" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].tau_v" valueReference="1510" description="Spool time constant" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].deadband" valueReference="1511" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].Q_N" valueReference="1512" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" min="1e-9" start="3.3333333333333335e-5"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].dp_N" valueReference="1513" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].p_tank" valueReference="1522" description="Tank pressure (absolute)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].V_t" valueReference="1514" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="L" min="1e-9" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].beta" valueReference="1515" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].C_tm" valueReference="1516" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" start="1e-12"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].D_m" valueReference="1517" description="Motor displacement" causality="parameter" variability="fixed">
      <Real unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="6.366197723675813e-5"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].J_m" valueReference="1518" description="Motor inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].b_m" valueReference="1519" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].N" valueReference="1520" description="Reducer ratio" causality="parameter" variability="fixed">
      <Real min="0.001" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].eta" valueReference="1521" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="0.001" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].p_relief" valueReference="1523" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].dp_relief" valueReference="1524" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].dp_makeup" valueReference="1525" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].omega_s" valueReference="1526" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].tau_coulomb" valueReference="1560" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].tau_stiction" valueReference="1561" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].omega_stribeck" valueReference="1562" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].omega_stick" valueReference="1565" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].seal_friction" valueReference="1563" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="actuator[5].underlap" valueReference="1564" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].K_v" valueReference="1130" description="Position-loop velocity gain" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="1000" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].T_i" valueReference="1131" description="Integral time (0: proportional only)" causality="parameter" variability="tunable">
      <Real unit="s" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].feedforward" valueReference="1132" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].velocity_damping" valueReference="1133" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable">
      <Real unit="s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].deadband_compensation" valueReference="1134" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].encoder_resolution" valueReference="1135" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].deadband_belief" valueReference="1136" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].design_supply" valueReference="1137" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="servo[1].sample_period" valueReference="1138" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].K_v" valueReference="1230" description="Position-loop velocity gain" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="1000" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].T_i" valueReference="1231" description="Integral time (0: proportional only)" causality="parameter" variability="tunable">
      <Real unit="s" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].feedforward" valueReference="1232" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].velocity_damping" valueReference="1233" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable">
      <Real unit="s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].deadband_compensation" valueReference="1234" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].encoder_resolution" valueReference="1235" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].deadband_belief" valueReference="1236" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].design_supply" valueReference="1237" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="servo[2].sample_period" valueReference="1238" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].K_v" valueReference="1330" description="Position-loop velocity gain" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="1000" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].T_i" valueReference="1331" description="Integral time (0: proportional only)" causality="parameter" variability="tunable">
      <Real unit="s" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].feedforward" valueReference="1332" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].velocity_damping" valueReference="1333" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable">
      <Real unit="s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].deadband_compensation" valueReference="1334" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].encoder_resolution" valueReference="1335" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].deadband_belief" valueReference="1336" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].design_supply" valueReference="1337" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="servo[3].sample_period" valueReference="1338" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].K_v" valueReference="1430" description="Position-loop velocity gain" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="1000" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].T_i" valueReference="1431" description="Integral time (0: proportional only)" causality="parameter" variability="tunable">
      <Real unit="s" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].feedforward" valueReference="1432" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].velocity_damping" valueReference="1433" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable">
      <Real unit="s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].deadband_compensation" valueReference="1434" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].encoder_resolution" valueReference="1435" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].deadband_belief" valueReference="1436" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].design_supply" valueReference="1437" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="servo[4].sample_period" valueReference="1438" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].K_v" valueReference="1530" description="Position-loop velocity gain" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="1000" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].T_i" valueReference="1531" description="Integral time (0: proportional only)" causality="parameter" variability="tunable">
      <Real unit="s" min="0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].feedforward" valueReference="1532" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].velocity_damping" valueReference="1533" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable">
      <Real unit="s" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].deadband_compensation" valueReference="1534" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].encoder_resolution" valueReference="1535" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].deadband_belief" valueReference="1536" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1" max="3" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].design_supply" valueReference="1537" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="servo[5].sample_period" valueReference="1538" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass.link2" valueReference="40" description="Mass of the element" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass_position.link2" valueReference="50" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.675"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass.J3_actuator" valueReference="41" description="Mass of the element" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass_position.J3_actuator" valueReference="51" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass.link3" valueReference="42" description="Mass of the element" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass_position.link3" valueReference="52" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.7424999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass.J4_actuator" valueReference="43" description="Mass of the element" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass_position.J4_actuator" valueReference="53" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass.J5_motor" valueReference="44" description="Mass of the element" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass_position.J5_motor" valueReference="54" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass.drill" valueReference="45" description="Mass of the element" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" start="13"/>
    </ScalarVariable>
    <ScalarVariable name="robot.mass_position.drill" valueReference="55" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="F_tool.x" valueReference="200" description="Force on the tool (world frame)" causality="input" variability="continuous">
      <Real unit="N" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tool.y" valueReference="201" description="Force on the tool (world frame)" causality="input" variability="continuous">
      <Real unit="N" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_tool.z" valueReference="202" description="Force on the tool (world frame)" causality="input" variability="continuous">
      <Real unit="N" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_target[1]" valueReference="210" description="Joint target for trajectory = 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.07653731468482425"/>
    </ScalarVariable>
    <ScalarVariable name="q_target[2]" valueReference="211" description="Joint target for trajectory = 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6151234736580986"/>
    </ScalarVariable>
    <ScalarVariable name="q_target[3]" valueReference="212" description="Joint target for trajectory = 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="1.2550901880134697"/>
    </ScalarVariable>
    <ScalarVariable name="q_target[4]" valueReference="213" description="Joint target for trajectory = 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0800862503897926"/>
    </ScalarVariable>
    <ScalarVariable name="q_target[5]" valueReference="214" description="Joint target for trajectory = 0" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-1.2722825949086978"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_target.x" valueReference="220" description="TCP target for trajectory = 1 (drill along +X)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="2.656"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_target.y" valueReference="221" description="TCP target for trajectory = 1 (drill along +X)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_target.z" valueReference="222" description="TCP target for trajectory = 1 (drill along +X)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.389"/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="230" description="Supply pressure of the power unit" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    </ScalarVariable>
    <ScalarVariable name="temperature" valueReference="231" description="Structure temperature (joint stiffness drift)" causality="input" variability="continuous">
      <Real unit="K" displayUnit="degC" min="200" max="400" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="tlm.c" valueReference="240" description="Wave variable arriving at the tool's transmission-line (TLM) port from the line's other end: the port pushes back along −X with F = c + Z_c·v_tcp.x, computed at every internal step (0 with tlm.Zc = 0: no port)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tlm.Zc" valueReference="241" description="Characteristic impedance Z_c of the TLM port's line (0: no port)" causality="input" variability="continuous">
      <Real unit="N.s/m" min="0" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_velocity.x" valueReference="312" description="TCP velocity J(q)·q̇" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_velocity.y" valueReference="313" description="TCP velocity J(q)·q̇" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_velocity.z" valueReference="314" description="TCP velocity J(q)·q̇" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="tlm.F" valueReference="316" description="Force of the TLM port on the tool, c + Z_c·tcp_velocity.x, pushing along −X (at the communication point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tlm.wave" valueReference="317" description="Wave variable the TLM port sends to the line's other end (its tlm.c there): c + 2·Z_c·v with v the tool's mean velocity along X over the last step; before the first step and in Model Exchange Z_c·tcp_velocity.x, the wave of an unloaded line (couple TLM in Co-Simulation)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.x" valueReference="300" description="Actual TCP position" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.y" valueReference="301" description="Actual TCP position" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.z" valueReference="302" description="Actual TCP position" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_ref.x" valueReference="303" description="TCP of an ideal rigid robot at the desired joint angles" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_ref.y" valueReference="304" description="TCP of an ideal rigid robot at the desired joint angles" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_ref.z" valueReference="305" description="TCP of an ideal rigid robot at the desired joint angles" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error.x" valueReference="306" description="tcp − tcp_ref" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error.y" valueReference="307" description="tcp − tcp_ref" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error.z" valueReference="308" description="tcp − tcp_ref" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error_max.x" valueReference="309" description="Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error_max.y" valueReference="310" description="Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tcp_error_max.z" valueReference="311" description="Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="321" description="Link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="322" description="Link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="323" description="Link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="324" description="Link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="325" description="Link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta[1]" valueReference="331" description="Motor-side angle, link-referred" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta[2]" valueReference="332" description="Motor-side angle, link-referred" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta[3]" valueReference="333" description="Motor-side angle, link-referred" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta[4]" valueReference="334" description="Motor-side angle, link-referred" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta[5]" valueReference="335" description="Motor-side angle, link-referred" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="deflection[1]" valueReference="341" description="Joint deflection θ − q" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="deflection[2]" valueReference="342" description="Joint deflection θ − q" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="deflection[3]" valueReference="343" description="Joint deflection θ − q" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="deflection[4]" valueReference="344" description="Joint deflection θ − q" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="deflection[5]" valueReference="345" description="Joint deflection θ − q" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[1]" valueReference="351" description="Gravity torque g(q) at the joint" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[2]" valueReference="352" description="Gravity torque g(q) at the joint" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[3]" valueReference="353" description="Gravity torque g(q) at the joint" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[4]" valueReference="354" description="Gravity torque g(q) at the joint" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_gravity[5]" valueReference="355" description="Gravity torque g(q) at the joint" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <ScalarVariable name="comp_angle[1]" valueReference="361" description="Compensation angle added to the command" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="comp_angle[2]" valueReference="362" description="Compensation angle added to the command" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="comp_angle[3]" valueReference="363" description="Compensation angle added to the command" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="comp_angle[4]" valueReference="364" description="Compensation angle added to the command" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="comp_angle[5]" valueReference="365" description="Compensation angle added to the command" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="spool[1]" valueReference="371" description="Valve spool position (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Fraction" unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="spool[2]" valueReference="372" description="Valve spool position (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Fraction" unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="spool[3]" valueReference="373" description="Valve spool position (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Fraction" unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="spool[4]" valueReference="374" description="Valve spool position (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Fraction" unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="spool[5]" valueReference="375" description="Valve spool position (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Fraction" unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="p_load[1]" valueReference="381" description="Load pressure p_A − p_B (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_load[2]" valueReference="382" description="Load pressure p_A − p_B (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_load[3]" valueReference="383" description="Load pressure p_A − p_B (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_load[4]" valueReference="384" description="Load pressure p_A − p_B (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_load[5]" valueReference="385" description="Load pressure p_A − p_B (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_A[1]" valueReference="441" description="Chamber A pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_A[2]" valueReference="442" description="Chamber A pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_A[3]" valueReference="443" description="Chamber A pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_A[4]" valueReference="444" description="Chamber A pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_A[5]" valueReference="445" description="Chamber A pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_B[1]" valueReference="451" description="Chamber B pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_B[2]" valueReference="452" description="Chamber B pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_B[3]" valueReference="453" description="Chamber B pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_B[4]" valueReference="454" description="Chamber B pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="p_B[5]" valueReference="455" description="Chamber B pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous">
      <Real declaredType="Pressure" unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="theta_cmd[1]" valueReference="401" description="Motor-side set-point" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_cmd[2]" valueReference="402" description="Motor-side set-point" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_cmd[3]" valueReference="403" description="Motor-side set-point" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_cmd[4]" valueReference="404" description="Motor-side set-point" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_cmd[5]" valueReference="405" description="Motor-side set-point" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[1]" valueReference="411" description="Desired link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[2]" valueReference="412" description="Desired link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[3]" valueReference="413" description="Desired link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[4]" valueReference="414" description="Desired link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_d[5]" valueReference="415" description="Desired link angle" causality="output" variability="continuous">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="Q_supply" valueReference="390" description="Flow drawn from the supply (negative: pushed back into it)" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <ScalarVariable name="Q_return" valueReference="392" description="Flow returned to the tank (negative: drawn from it by the make-up valves)" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <ScalarVariable name="energy.supplied" valueReference="460" description="Energy drawn from the supply, p_s·Q_supply − p_t·Q_return (with ideal actuators: their drive)" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.external" valueReference="461" description="Work of the tool force on the arm" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.input_steps" valueReference="462" description="Work of input steps on the joint springs (stiffness change with temperature; jumps of the ideal actuators' command)" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.throttling" valueReference="463" description="Loss across the valve lands" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.leakage" valueReference="464" description="Loss by the motors' cross-port leakage" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.relief" valueReference="465" description="Loss in the cross-port relief valves" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.makeup" valueReference="466" description="Loss in the make-up check valves" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.reducer_friction" valueReference="467" description="Loss by the reducers' mesh friction" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.motor_viscous" valueReference="468" description="Loss by the motors' viscous friction" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.joint_damping" valueReference="469" description="Loss in the joint dampers (in contact only, with backlash)" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.end_stops" valueReference="470" description="Loss in the end stops" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.friction" valueReference="476" description="Loss by dry friction: the motors' Coulomb, Stribeck and seal friction and the joints' bearing friction" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="471" description="Kinetic energy of the arm and the motors" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="472" description="Potential energy of the arm in gravity" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.elastic" valueReference="473" description="Energy in the joint springs and end stops" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.oil" valueReference="474" description="Compression energy of the oil" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="energy.balance" valueReference="475" description="supplied + external + input_steps − losses − (stored − stored at the start): zero up to the integration's accuracy" causality="output" variability="continuous">
      <Real declaredType="Energy" unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="friction_mode[1]" valueReference="431" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="encoder_count[1]" valueReference="481" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="friction_mode[2]" valueReference="432" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="encoder_count[2]" valueReference="482" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="friction_mode[3]" valueReference="433" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="encoder_count[3]" valueReference="483" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="friction_mode[4]" valueReference="434" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="encoder_count[4]" valueReference="484" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="friction_mode[5]" valueReference="435" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="encoder_count[5]" valueReference="485" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bearing_mode[1]" valueReference="511" description="The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bearing_mode[2]" valueReference="512" description="The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bearing_mode[3]" valueReference="513" description="The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bearing_mode[4]" valueReference="514" description="The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bearing_mode[5]" valueReference="515" description="The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="event.J1.friction" valueReference="491" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J2.friction" valueReference="492" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J3.friction" valueReference="493" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J4.friction" valueReference="494" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J5.friction" valueReference="495" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J1.encoder" valueReference="496" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="event.J2.encoder" valueReference="497" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="event.J3.encoder" valueReference="498" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="event.J4.encoder" valueReference="499" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="event.J5.encoder" valueReference="500" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="event.J1.bearing" valueReference="501" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J2.bearing" valueReference="502" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J3.bearing" valueReference="503" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J4.bearing" valueReference="504" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="event.J5.bearing" valueReference="505" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="solver.steps" valueReference="420" description="Integration steps accepted in the last doStep" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver.rejected" valueReference="421" description="Integration steps rejected by the error control in the last doStep" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver.min_step" valueReference="422" description="Smallest accepted integration step in the last doStep (0 before the first)" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step_size" valueReference="423" description="The step the error control proposes next (carried into the next doStep; 0 = estimated anew)" causality="output" variability="continuous">
      <Real unit="s" displayUnit="ms"/>
    </ScalarVariable>
    <ScalarVariable name="solver.total_steps" valueReference="424" description="Integration steps accepted since the start" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="command_valid" valueReference="391" description="False while an external target is unreachable and the last valid command is held" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="x.q[1]" valueReference="3000" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.q[1])" valueReference="3100" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="416"/>
    </ScalarVariable>
    <ScalarVariable name="x.q[2]" valueReference="3001" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.q[2])" valueReference="3101" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="418"/>
    </ScalarVariable>
    <ScalarVariable name="x.q[3]" valueReference="3002" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.q[3])" valueReference="3102" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="420"/>
    </ScalarVariable>
    <ScalarVariable name="x.q[4]" valueReference="3003" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.q[4])" valueReference="3103" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="422"/>
    </ScalarVariable>
    <ScalarVariable name="x.q[5]" valueReference="3004" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.q[5])" valueReference="3104" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="424"/>
    </ScalarVariable>
    <ScalarVariable name="x.qd[1]" valueReference="3005" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.qd[1])" valueReference="3105" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="426"/>
    </ScalarVariable>
    <ScalarVariable name="x.qd[2]" valueReference="3006" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.qd[2])" valueReference="3106" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="428"/>
    </ScalarVariable>
    <ScalarVariable name="x.qd[3]" valueReference="3007" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.qd[3])" valueReference="3107" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="430"/>
    </ScalarVariable>
    <ScalarVariable name="x.qd[4]" valueReference="3008" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.qd[4])" valueReference="3108" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="432"/>
    </ScalarVariable>
    <ScalarVariable name="x.qd[5]" valueReference="3009" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.qd[5])" valueReference="3109" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="434"/>
    </ScalarVariable>
    <ScalarVariable name="x.spool[1]" valueReference="3010" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.spool[1])" valueReference="3110" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="1/s" derivative="436"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_A[1]" valueReference="3011" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_A[1])" valueReference="3111" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="438"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_B[1]" valueReference="3012" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_B[1])" valueReference="3112" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="440"/>
    </ScalarVariable>
    <ScalarVariable name="x.omega[1]" valueReference="3013" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.omega[1])" valueReference="3113" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="442"/>
    </ScalarVariable>
    <ScalarVariable name="x.theta[1]" valueReference="3014" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.theta[1])" valueReference="3114" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="444"/>
    </ScalarVariable>
    <ScalarVariable name="x.servo_integral[1]" valueReference="3015" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x.servo_integral[1])" valueReference="3115" description="Its time derivative" causality="local" variability="continuous">
      <Real derivative="446"/>
    </ScalarVariable>
    <ScalarVariable name="x.spool[2]" valueReference="3016" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.spool[2])" valueReference="3116" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="1/s" derivative="448"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_A[2]" valueReference="3017" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_A[2])" valueReference="3117" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="450"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_B[2]" valueReference="3018" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_B[2])" valueReference="3118" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="452"/>
    </ScalarVariable>
    <ScalarVariable name="x.omega[2]" valueReference="3019" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.omega[2])" valueReference="3119" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="454"/>
    </ScalarVariable>
    <ScalarVariable name="x.theta[2]" valueReference="3020" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.theta[2])" valueReference="3120" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="456"/>
    </ScalarVariable>
    <ScalarVariable name="x.servo_integral[2]" valueReference="3021" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x.servo_integral[2])" valueReference="3121" description="Its time derivative" causality="local" variability="continuous">
      <Real derivative="458"/>
    </ScalarVariable>
    <ScalarVariable name="x.spool[3]" valueReference="3022" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.spool[3])" valueReference="3122" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="1/s" derivative="460"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_A[3]" valueReference="3023" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_A[3])" valueReference="3123" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="462"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_B[3]" valueReference="3024" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_B[3])" valueReference="3124" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="464"/>
    </ScalarVariable>
    <ScalarVariable name="x.omega[3]" valueReference="3025" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.omega[3])" valueReference="3125" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="466"/>
    </ScalarVariable>
    <ScalarVariable name="x.theta[3]" valueReference="3026" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.theta[3])" valueReference="3126" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="468"/>
    </ScalarVariable>
    <ScalarVariable name="x.servo_integral[3]" valueReference="3027" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x.servo_integral[3])" valueReference="3127" description="Its time derivative" causality="local" variability="continuous">
      <Real derivative="470"/>
    </ScalarVariable>
    <ScalarVariable name="x.spool[4]" valueReference="3028" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.spool[4])" valueReference="3128" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="1/s" derivative="472"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_A[4]" valueReference="3029" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_A[4])" valueReference="3129" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="474"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_B[4]" valueReference="3030" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_B[4])" valueReference="3130" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="476"/>
    </ScalarVariable>
    <ScalarVariable name="x.omega[4]" valueReference="3031" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.omega[4])" valueReference="3131" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="478"/>
    </ScalarVariable>
    <ScalarVariable name="x.theta[4]" valueReference="3032" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.theta[4])" valueReference="3132" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="480"/>
    </ScalarVariable>
    <ScalarVariable name="x.servo_integral[4]" valueReference="3033" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x.servo_integral[4])" valueReference="3133" description="Its time derivative" causality="local" variability="continuous">
      <Real derivative="482"/>
    </ScalarVariable>
    <ScalarVariable name="x.spool[5]" valueReference="3034" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="1" displayUnit="%"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.spool[5])" valueReference="3134" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="1/s" derivative="484"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_A[5]" valueReference="3035" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_A[5])" valueReference="3135" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="486"/>
    </ScalarVariable>
    <ScalarVariable name="x.p_B[5]" valueReference="3036" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.p_B[5])" valueReference="3136" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="488"/>
    </ScalarVariable>
    <ScalarVariable name="x.omega[5]" valueReference="3037" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.omega[5])" valueReference="3137" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="490"/>
    </ScalarVariable>
    <ScalarVariable name="x.theta[5]" valueReference="3038" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.theta[5])" valueReference="3138" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="492"/>
    </ScalarVariable>
    <ScalarVariable name="x.servo_integral[5]" valueReference="3039" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x.servo_integral[5])" valueReference="3139" description="Its time derivative" causality="local" variability="continuous">
      <Real derivative="494"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.supplied" valueReference="3040" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.supplied)" valueReference="3140" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="496"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.external" valueReference="3041" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.external)" valueReference="3141" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="498"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.throttling" valueReference="3042" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.throttling)" valueReference="3142" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="500"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.leakage" valueReference="3043" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.leakage)" valueReference="3143" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="502"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.relief" valueReference="3044" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.relief)" valueReference="3144" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="504"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.makeup" valueReference="3045" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.makeup)" valueReference="3145" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="506"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.reducer_friction" valueReference="3046" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.reducer_friction)" valueReference="3146" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="508"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.motor_viscous" valueReference="3047" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.motor_viscous)" valueReference="3147" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="510"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.joint_damping" valueReference="3048" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.joint_damping)" valueReference="3148" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="512"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.end_stops" valueReference="3049" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.end_stops)" valueReference="3149" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="514"/>
    </ScalarVariable>
    <ScalarVariable name="x.energy.friction" valueReference="3050" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous">
      <Real unit="J" displayUnit="kJ"/>
    </ScalarVariable>
    <ScalarVariable name="der(x.energy.friction)" valueReference="3150" description="Its time derivative" causality="local" variability="continuous">
      <Real unit="W" derivative="516"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="289" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="290" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="291" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="292" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="293" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="294" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="295" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="296" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="297" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="298" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="299" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="300" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="301" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="302" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="303" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="304" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="305" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="306" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="307" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="308" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="309" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="310" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="311" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="312" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="313" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="314" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="315" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="316" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="317" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="318" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="319" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="320" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="321" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="322" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="323" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="324" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="325" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="326" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="327" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="328" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="329" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="330" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="331" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="332" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="333" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="334" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="335" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="336" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="337" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="338" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="339" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="340" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="341" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="342" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="343" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="344" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="345" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="346" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="347" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="348" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="349" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="350" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="351" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="352" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="353" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="354" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="355" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="356" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="357" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="358" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="359" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="360" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
      <Unknown index="361" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="362" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="363" dependencies="496"/>
      <Unknown index="364" dependencies="498"/>
      <Unknown index="365" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="366" dependencies="500"/>
      <Unknown index="367" dependencies="502"/>
      <Unknown index="368" dependencies="504"/>
      <Unknown index="369" dependencies="506"/>
      <Unknown index="370" dependencies="508"/>
      <Unknown index="371" dependencies="510"/>
      <Unknown index="372" dependencies="512"/>
      <Unknown index="373" dependencies="514"/>
      <Unknown index="374" dependencies="516"/>
      <Unknown index="375" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="376" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="377" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="378" dependencies="416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="379" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494 496 498 500 502 504 506 508 510 512 514 516"/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288"/>
    </Outputs>
    <Derivatives>
      <Unknown index="417" dependencies="426"/>
      <Unknown index="419" dependencies="428"/>
      <Unknown index="421" dependencies="430"/>
      <Unknown index="423" dependencies="432"/>
      <Unknown index="425" dependencies="434"/>
      <Unknown index="427" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 442 444 454 456 466 468 478 480 490 492"/>
      <Unknown index="429" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 442 444 454 456 466 468 478 480 490 492"/>
      <Unknown index="431" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 442 444 454 456 466 468 478 480 490 492"/>
      <Unknown index="433" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 442 444 454 456 466 468 478 480 490 492"/>
      <Unknown index="435" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 442 444 454 456 466 468 478 480 490 492"/>
      <Unknown index="437" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 426 436 438 440 442 444 446"/>
      <Unknown index="439" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 426 436 438 440 442 444 446"/>
      <Unknown index="441" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 426 436 438 440 442 444 446"/>
      <Unknown index="443" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 426 436 438 440 442 444 446"/>
      <Unknown index="445" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 426 436 438 440 442 444 446"/>
      <Unknown index="447" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 426 436 438 440 442 444 446"/>
      <Unknown index="449" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 418 428 448 450 452 454 456 458"/>
      <Unknown index="451" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 418 428 448 450 452 454 456 458"/>
      <Unknown index="453" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 418 428 448 450 452 454 456 458"/>
      <Unknown index="455" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 418 428 448 450 452 454 456 458"/>
      <Unknown index="457" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 418 428 448 450 452 454 456 458"/>
      <Unknown index="459" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 418 428 448 450 452 454 456 458"/>
      <Unknown index="461" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 420 430 460 462 464 466 468 470"/>
      <Unknown index="463" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 420 430 460 462 464 466 468 470"/>
      <Unknown index="465" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 420 430 460 462 464 466 468 470"/>
      <Unknown index="467" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 420 430 460 462 464 466 468 470"/>
      <Unknown index="469" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 420 430 460 462 464 466 468 470"/>
      <Unknown index="471" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 420 430 460 462 464 466 468 470"/>
      <Unknown index="473" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 422 432 472 474 476 478 480 482"/>
      <Unknown index="475" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 422 432 472 474 476 478 480 482"/>
      <Unknown index="477" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 422 432 472 474 476 478 480 482"/>
      <Unknown index="479" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 422 432 472 474 476 478 480 482"/>
      <Unknown index="481" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 422 432 472 474 476 478 480 482"/>
      <Unknown index="483" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 422 432 472 474 476 478 480 482"/>
      <Unknown index="485" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 424 434 484 486 488 490 492 494"/>
      <Unknown index="487" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 424 434 484 486 488 490 492 494"/>
      <Unknown index="489" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 424 434 484 486 488 490 492 494"/>
      <Unknown index="491" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 424 434 484 486 488 490 492 494"/>
      <Unknown index="493" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 424 434 484 486 488 490 492 494"/>
      <Unknown index="495" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 424 434 484 486 488 490 492 494"/>
      <Unknown index="497" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="499" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="501" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="503" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="505" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="507" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="509" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="511" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="513" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="515" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
      <Unknown index="517" dependencies="274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 416 418 420 422 424 426 428 430 432 434 436 438 440 442 444 446 448 450 452 454 456 458 460 462 464 466 468 470 472 474 476 478 480 482 484 486 488 490 492 494"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
