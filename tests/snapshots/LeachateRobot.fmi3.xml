<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="LeachateRobot" instantiationToken="{482b6be6-685e-27d7-0d28-fe6f7d1a67c0}" description="Hydraulically driven, compliant 5-DOF leachate-grid cleaning robot with feedforward gravity compensation (controller + plant)" author="leachate-robot project" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmu-src 0.2.0 (Rust FMI exporter)" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="LeachateRobot" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="true" providesAdjointDerivatives="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="LeachateRobot" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="false" providesAdjointDerivatives="false" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Float64Type name="Angle" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Energy" quantity="Energy" unit="J" displayUnit="kJ"/>
    <Float64Type name="Fraction" quantity="Fraction" unit="1" displayUnit="%"/>
    <Float64Type name="Length" quantity="Length" unit="m" displayUnit="mm"/>
    <Float64Type name="Pressure" quantity="Pressure" unit="Pa" displayUnit="MPa"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m" displayUnit="kN.m"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and informational messages"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="All of the above"/>
    <Category name="logController" description="Controller events: targets out of reach, holds, calibration"/>
    <Category name="logSolver" description="Integrator statistics of every doStep: steps, rejections, step sizes, Jacobians, factorisations"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="40" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4294967040" causality="independent" variability="continuous" description="Simulation time"/>
    <Int32 name="compensation" valueReference="1" description="Gravity compensator: 0 off, 1 paper (J2+J3, lumped model), 2 full (all joints), 3 full + tool-force feedforward" causality="parameter" variability="tunable" min="0" max="3" start="2"/>
    <Boolean name="hydraulics" valueReference="2" description="Hydraulic actuators; false: the motor side follows the command exactly (the paper's ideal actuators)" causality="parameter" variability="fixed" start="true"/>
    <Int32 name="trajectory" valueReference="3" description="Command source: 0 external joint targets q_target, 1 external TCP target tcp_target, 2 the paper's line B→C" causality="parameter" variability="fixed" min="0" max="2" start="2"/>
    <Boolean name="calibration" valueReference="4" description="Teach-in calibration at pose A (2756, 150, 389) mm before the run" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="comp.stiffness_scale" valueReference="5" description="Compensator's belief of the joint stiffnesses relative to the truth" causality="parameter" variability="tunable" min="0.1" max="10" start="1"/>
    <Float64 name="comp.mass_scale" valueReference="6" description="Compensator's belief of the masses relative to the truth" causality="parameter" variability="tunable" min="0.1" max="10" start="1"/>
    <Float64 name="comp.length_scale" valueReference="7" description="Compensator's belief of the lengths (lever arms) relative to the truth" causality="parameter" variability="tunable" min="0.1" max="10" start="1"/>
    <Float64 name="comp.lash_scale" valueReference="60" description="Compensator's belief of the reducers' backlash relative to the truth (0: it ignores the backlash, as the paper's does; 1: it adds half the play in the direction of each joint's gravity torque)" causality="parameter" variability="tunable" min="0" max="2" start="0"/>
    <Float64 name="comp.stiffness" valueReference="1073743014" description="Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it" causality="parameter" variability="tunable" unit="N.m/rad" min="0" start="0 0 0 0 0"><Dimension start="5"/></Float64>
    <Float64 name="comp.lash" valueReference="1073743015" description="Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)" causality="parameter" variability="tunable" unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1 -1 -1 -1 -1"><Dimension start="5"/></Float64>
    <Float64 name="traj.ripple_amplitude" valueReference="8" description="Scenario A: velocity ripple amplitude A added to the ripple joint, ω + A·sin(2πft)" causality="parameter" variability="tunable" unit="rad/s" displayUnit="deg/s" min="0" max="1" start="0"/>
    <Float64 name="traj.ripple_frequency" valueReference="9" description="Scenario A: ripple frequency f" causality="parameter" variability="tunable" unit="Hz" min="0" max="100" start="2"/>
    <Int32 name="traj.ripple_joint" valueReference="10" description="The joint that carries the ripple" causality="parameter" variability="fixed" min="1" max="5" start="2"/>
    <Float64 name="traj.ramp_time" valueReference="11" description="Raised-cosine velocity ramp at each end of the line (the line still takes traj.duration)" causality="parameter" variability="fixed" unit="s" min="0" max="20" start="1"/>
    <Float64 name="traj.duration" valueReference="12" description="Time to travel B→C" causality="parameter" variability="fixed" unit="s" min="0.1" start="40"/>
    <Float64 name="traj.start.x" valueReference="13" description="Start B of the line" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="2.656"/>
    <Float64 name="traj.start.y" valueReference="14" description="Start B of the line" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.15"/>
    <Float64 name="traj.start.z" valueReference="15" description="Start B of the line" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.389"/>
    <Float64 name="traj.end.x" valueReference="16" description="End C of the line" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="2.856"/>
    <Float64 name="traj.end.y" valueReference="17" description="End C of the line" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.15"/>
    <Float64 name="traj.end.z" valueReference="18" description="End C of the line" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.389"/>
    <Int32 name="preset" valueReference="38" description="Values of the effect parameters left negative: 0 paper (no motor or joint friction beyond the reducers' efficiency, no backlash, no underlap, ideal encoder, exact deadband belief), 1 realistic (every effect at its documented value)" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="oil_temperature" valueReference="39" description="Oil temperature, held by the power unit's cooler: sets the viscosity (leakage, motor viscous friction) and the bulk modulus from their values at 40 °C" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="253.15" max="373.15" start="313.15"/>
    <Float64 name="calibration.residual.x" valueReference="22" description="TCP error the teach-in at A leaves (0: perfect calibration)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-0.01" max="0.01" start="0"/>
    <Float64 name="calibration.residual.y" valueReference="23" description="TCP error the teach-in at A leaves (0: perfect calibration)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-0.01" max="0.01" start="0"/>
    <Float64 name="calibration.residual.z" valueReference="24" description="TCP error the teach-in at A leaves (0: perfect calibration)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-0.01" max="0.01" start="0"/>
    <Float64 name="solver.max_step" valueReference="19" description="Largest internal step of the integrator; 0 = 1 s or the communication step if longer (outputs inside a step are its cubic interpolant, which over longer steps at rest strays from the state; the error control decides below it)" causality="parameter" variability="tunable" unit="s" displayUnit="ms" min="0" max="1" start="0"/>
    <Float64 name="solver.tolerance" valueReference="25" description="Relative tolerance of the integrator (1e-12 at the least); 0 = the host's fmi2SetupExperiment tolerance, or the DefaultExperiment's 1e-6 when the host defines none" causality="parameter" variability="tunable" min="0" max="0.1" start="0"/>
    <Float64 name="solver.atol_angle" valueReference="26" description="Absolute tolerance of the link and motor angles (and of the servo integrators, in rad·s)" causality="parameter" variability="tunable" unit="rad" min="1e-15" max="1" start="1e-9"/>
    <Float64 name="solver.atol_rate" valueReference="27" description="Absolute tolerance of the link and motor angular rates" causality="parameter" variability="tunable" unit="rad/s" min="1e-15" max="1" start="1e-7"/>
    <Float64 name="solver.atol_pressure" valueReference="28" description="Absolute tolerance of the load pressures" causality="parameter" variability="tunable" unit="Pa" displayUnit="MPa" min="1e-6" max="1000000" start="10"/>
    <Float64 name="solver.atol_spool" valueReference="29" description="Absolute tolerance of the spool positions (fraction of full opening)" causality="parameter" variability="tunable" min="1e-15" max="1" start="1e-7"/>
    <Float64 name="solver.energy_scale" valueReference="37" description="Energy below which the energy integrals (the `energy.*` outputs) are error-controlled in absolute terms: their absolute tolerance is the relative tolerance times this" causality="parameter" variability="tunable" unit="J" min="1e-6" max="1000000000" start="10"/>
    <Boolean name="solver.interpolate" valueReference="36" description="Let internal steps run past communication points while the inputs stay the same and interpolate the values there (cubic Hermite); false: every doStep ends an internal step" causality="parameter" variability="tunable" start="true"/>
    <Int32 name="solver.method" valueReference="35" description="Integration method: 0 ROS34PW2 (L-stable Rosenbrock-W, order 3 with embedded order 2), 1 ROS2 (order 2 with embedded order 1)" causality="parameter" variability="tunable" min="0" max="1" start="0"/>
    <Float64 name="tcp_error.sample_period" valueReference="425" description="tcp_error_max also takes |tcp_error| at the instants k·sample_period inside every doStep, from the integrator's dense output, so that it does not depend on the host's communication step; 0 = at communication points only" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" max="1" start="0.01"/>
    <Float64 name="robot.gravity" valueReference="20" description="Gravitational acceleration along −Z" causality="parameter" variability="fixed" unit="m/s2" min="0" max="30" start="9.81"/>
    <Float64 name="robot.stiffness_temp_coeff" valueReference="21" description="Relative joint-stiffness change per kelvin from 20 °C" causality="parameter" variability="fixed" unit="1/K" min="-0.01" max="0.01" start="-0.00125"/>
    <Float64 name="robot.a1" valueReference="30" description="J2 axis forward of the J1 axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.25"/>
    <Float64 name="robot.h1" valueReference="31" description="J2 axis above the J1 foot" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="1.1"/>
    <Float64 name="robot.L2" valueReference="32" description="Link 2, J2 → J3" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.001" start="1.5"/>
    <Float64 name="robot.L3" valueReference="33" description="Link 3, J3 → wrist centre" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.001" start="1.65"/>
    <Float64 name="robot.L5" valueReference="34" description="Wrist centre → TCP along the drill" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.001" start="0.7"/>
    <Float64 name="joint[1].stiffness" valueReference="1100" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    <Float64 name="joint[1].min" valueReference="1102" description="Lower joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="-2.9670597283903604"/>
    <Float64 name="joint[1].max" valueReference="1103" description="Upper joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="2.9670597283903604"/>
    <Float64 name="joint[1].stop_stiffness" valueReference="1104" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    <Float64 name="joint[1].stop_damping" valueReference="1105" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed" unit="s/rad" min="0" start="2"/>
    <Float64 name="joint[1].armature" valueReference="1106" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0"/>
    <Float64 name="joint[2].stiffness" valueReference="1200" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    <Float64 name="joint[2].min" valueReference="1202" description="Lower joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="0.3490658503988659"/>
    <Float64 name="joint[2].max" valueReference="1203" description="Upper joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="1.7453292519943295"/>
    <Float64 name="joint[2].stop_stiffness" valueReference="1204" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="2000000"/>
    <Float64 name="joint[2].stop_damping" valueReference="1205" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed" unit="s/rad" min="0" start="2"/>
    <Float64 name="joint[2].armature" valueReference="1206" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0"/>
    <Float64 name="joint[3].stiffness" valueReference="1300" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="1200000"/>
    <Float64 name="joint[3].min" valueReference="1302" description="Lower joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="1.0471975511965976"/>
    <Float64 name="joint[3].max" valueReference="1303" description="Upper joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="3.141592653589793"/>
    <Float64 name="joint[3].stop_stiffness" valueReference="1304" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="1200000"/>
    <Float64 name="joint[3].stop_damping" valueReference="1305" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed" unit="s/rad" min="0" start="2"/>
    <Float64 name="joint[3].armature" valueReference="1306" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0"/>
    <Float64 name="joint[4].stiffness" valueReference="1400" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="600000"/>
    <Float64 name="joint[4].min" valueReference="1402" description="Lower joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="-3.141592653589793"/>
    <Float64 name="joint[4].max" valueReference="1403" description="Upper joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="3.141592653589793"/>
    <Float64 name="joint[4].stop_stiffness" valueReference="1404" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="600000"/>
    <Float64 name="joint[4].stop_damping" valueReference="1405" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed" unit="s/rad" min="0" start="2"/>
    <Float64 name="joint[4].armature" valueReference="1406" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.03"/>
    <Float64 name="joint[5].stiffness" valueReference="1500" description="Torsional stiffness at 20 °C" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="111000"/>
    <Float64 name="joint[5].min" valueReference="1502" description="Lower joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="-2.356194490192345"/>
    <Float64 name="joint[5].max" valueReference="1503" description="Upper joint limit" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" start="2.356194490192345"/>
    <Float64 name="joint[5].stop_stiffness" valueReference="1504" description="Stiffness of the end stops beyond the joint limits" causality="parameter" variability="fixed" unit="N.m/rad" displayUnit="N.m/deg" min="1" start="111000"/>
    <Float64 name="joint[5].stop_damping" valueReference="1505" description="Hunt–Crossley damping of the end stops (per rad/s of penetration rate)" causality="parameter" variability="fixed" unit="s/rad" min="0" start="2"/>
    <Float64 name="joint[5].armature" valueReference="1506" description="Inertia turning with the joint about its own axis (output flange, bearing, the parts the link masses leave out)" causality="parameter" variability="fixed" unit="kg.m2" min="0" start="0.016"/>
    <Float64 name="joint[1].damping" valueReference="1101" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="1000"/>
    <Float64 name="joint[2].damping" valueReference="1201" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="2000"/>
    <Float64 name="joint[3].damping" valueReference="1301" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="700"/>
    <Float64 name="joint[4].damping" valueReference="1401" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="30"/>
    <Float64 name="joint[5].damping" valueReference="1501" description="Joint damping on θ̇ − q̇" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="15"/>
    <Float64 name="joint[1].friction" valueReference="1107" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[2].friction" valueReference="1207" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[3].friction" valueReference="1307" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[4].friction" valueReference="1407" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[5].friction" valueReference="1507" description="Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[1].stiction" valueReference="1108" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[2].stiction" valueReference="1208" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[3].stiction" valueReference="1308" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[4].stiction" valueReference="1408" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[5].stiction" valueReference="1508" description="Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="joint[1].lash" valueReference="1109" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    <Float64 name="joint[2].lash" valueReference="1209" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    <Float64 name="joint[3].lash" valueReference="1309" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    <Float64 name="joint[4].lash" valueReference="1409" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    <Float64 name="joint[5].lash" valueReference="1509" description="Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.1" start="-1"/>
    <Float64 name="actuator[1].tau_v" valueReference="1110" description="Spool time constant" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    <Float64 name="actuator[1].deadband" valueReference="1111" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" start="0.015"/>
    <Float64 name="actuator[1].Q_N" valueReference="1112" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed" unit="m3/s" displayUnit="L/min" min="1e-9" start="0.0001666666666666667"/>
    <Float64 name="actuator[1].dp_N" valueReference="1113" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    <Float64 name="actuator[1].p_tank" valueReference="1122" description="Tank pressure (absolute)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    <Float64 name="actuator[1].V_t" valueReference="1114" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed" unit="m3" displayUnit="L" min="1e-9" start="0.0005"/>
    <Float64 name="actuator[1].beta" valueReference="1115" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    <Float64 name="actuator[1].C_tm" valueReference="1116" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="m3/(s.Pa)" min="0" start="5e-13"/>
    <Float64 name="actuator[1].D_m" valueReference="1117" description="Motor displacement" causality="parameter" variability="fixed" unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="5.09295817894065e-6"/>
    <Float64 name="actuator[1].J_m" valueReference="1118" description="Motor inertia" causality="parameter" variability="fixed" unit="kg.m2" min="1e-9" start="0.0005"/>
    <Float64 name="actuator[1].b_m" valueReference="1119" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.01"/>
    <Float64 name="actuator[1].N" valueReference="1120" description="Reducer ratio" causality="parameter" variability="fixed" min="0.001" start="100"/>
    <Float64 name="actuator[1].eta" valueReference="1121" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.001" start="0.85"/>
    <Float64 name="actuator[1].p_relief" valueReference="1123" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    <Float64 name="actuator[1].dp_relief" valueReference="1124" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    <Float64 name="actuator[1].dp_makeup" valueReference="1125" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    <Float64 name="actuator[1].omega_s" valueReference="1126" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    <Float64 name="actuator[1].tau_coulomb" valueReference="1160" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[1].tau_stiction" valueReference="1161" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[1].omega_stribeck" valueReference="1162" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    <Float64 name="actuator[1].omega_stick" valueReference="1165" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    <Float64 name="actuator[1].seal_friction" valueReference="1163" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    <Float64 name="actuator[1].underlap" valueReference="1164" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    <Float64 name="actuator[2].tau_v" valueReference="1210" description="Spool time constant" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    <Float64 name="actuator[2].deadband" valueReference="1211" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" start="0.015"/>
    <Float64 name="actuator[2].Q_N" valueReference="1212" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed" unit="m3/s" displayUnit="L/min" min="1e-9" start="0.0001666666666666667"/>
    <Float64 name="actuator[2].dp_N" valueReference="1213" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    <Float64 name="actuator[2].p_tank" valueReference="1222" description="Tank pressure (absolute)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    <Float64 name="actuator[2].V_t" valueReference="1214" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed" unit="m3" displayUnit="L" min="1e-9" start="0.0005"/>
    <Float64 name="actuator[2].beta" valueReference="1215" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    <Float64 name="actuator[2].C_tm" valueReference="1216" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="m3/(s.Pa)" min="0" start="5e-13"/>
    <Float64 name="actuator[2].D_m" valueReference="1217" description="Motor displacement" causality="parameter" variability="fixed" unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="5.09295817894065e-6"/>
    <Float64 name="actuator[2].J_m" valueReference="1218" description="Motor inertia" causality="parameter" variability="fixed" unit="kg.m2" min="1e-9" start="0.0005"/>
    <Float64 name="actuator[2].b_m" valueReference="1219" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.01"/>
    <Float64 name="actuator[2].N" valueReference="1220" description="Reducer ratio" causality="parameter" variability="fixed" min="0.001" start="100"/>
    <Float64 name="actuator[2].eta" valueReference="1221" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.001" start="0.85"/>
    <Float64 name="actuator[2].p_relief" valueReference="1223" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    <Float64 name="actuator[2].dp_relief" valueReference="1224" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    <Float64 name="actuator[2].dp_makeup" valueReference="1225" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    <Float64 name="actuator[2].omega_s" valueReference="1226" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    <Float64 name="actuator[2].tau_coulomb" valueReference="1260" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[2].tau_stiction" valueReference="1261" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[2].omega_stribeck" valueReference="1262" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    <Float64 name="actuator[2].omega_stick" valueReference="1265" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    <Float64 name="actuator[2].seal_friction" valueReference="1263" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    <Float64 name="actuator[2].underlap" valueReference="1264" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    <Float64 name="actuator[3].tau_v" valueReference="1310" description="Spool time constant" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    <Float64 name="actuator[3].deadband" valueReference="1311" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" start="0.015"/>
    <Float64 name="actuator[3].Q_N" valueReference="1312" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed" unit="m3/s" displayUnit="L/min" min="1e-9" start="8.333333333333334e-5"/>
    <Float64 name="actuator[3].dp_N" valueReference="1313" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    <Float64 name="actuator[3].p_tank" valueReference="1322" description="Tank pressure (absolute)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    <Float64 name="actuator[3].V_t" valueReference="1314" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed" unit="m3" displayUnit="L" min="1e-9" start="0.0003"/>
    <Float64 name="actuator[3].beta" valueReference="1315" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    <Float64 name="actuator[3].C_tm" valueReference="1316" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="m3/(s.Pa)" min="0" start="5e-13"/>
    <Float64 name="actuator[3].D_m" valueReference="1317" description="Motor displacement" causality="parameter" variability="fixed" unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="1.9894367886486917e-6"/>
    <Float64 name="actuator[3].J_m" valueReference="1318" description="Motor inertia" causality="parameter" variability="fixed" unit="kg.m2" min="1e-9" start="0.0002"/>
    <Float64 name="actuator[3].b_m" valueReference="1319" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.005"/>
    <Float64 name="actuator[3].N" valueReference="1320" description="Reducer ratio" causality="parameter" variability="fixed" min="0.001" start="80"/>
    <Float64 name="actuator[3].eta" valueReference="1321" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.001" start="0.85"/>
    <Float64 name="actuator[3].p_relief" valueReference="1323" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    <Float64 name="actuator[3].dp_relief" valueReference="1324" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    <Float64 name="actuator[3].dp_makeup" valueReference="1325" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    <Float64 name="actuator[3].omega_s" valueReference="1326" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    <Float64 name="actuator[3].tau_coulomb" valueReference="1360" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[3].tau_stiction" valueReference="1361" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[3].omega_stribeck" valueReference="1362" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    <Float64 name="actuator[3].omega_stick" valueReference="1365" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    <Float64 name="actuator[3].seal_friction" valueReference="1363" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    <Float64 name="actuator[3].underlap" valueReference="1364" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    <Float64 name="actuator[4].tau_v" valueReference="1410" description="Spool time constant" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    <Float64 name="actuator[4].deadband" valueReference="1411" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" start="0.015"/>
    <Float64 name="actuator[4].Q_N" valueReference="1412" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed" unit="m3/s" displayUnit="L/min" min="1e-9" start="3.3333333333333335e-5"/>
    <Float64 name="actuator[4].dp_N" valueReference="1413" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    <Float64 name="actuator[4].p_tank" valueReference="1422" description="Tank pressure (absolute)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    <Float64 name="actuator[4].V_t" valueReference="1414" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed" unit="m3" displayUnit="L" min="1e-9" start="0.0002"/>
    <Float64 name="actuator[4].beta" valueReference="1415" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    <Float64 name="actuator[4].C_tm" valueReference="1416" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="m3/(s.Pa)" min="0" start="5e-13"/>
    <Float64 name="actuator[4].D_m" valueReference="1417" description="Motor displacement" causality="parameter" variability="fixed" unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="6.366197723675813e-7"/>
    <Float64 name="actuator[4].J_m" valueReference="1418" description="Motor inertia" causality="parameter" variability="fixed" unit="kg.m2" min="1e-9" start="0.0001"/>
    <Float64 name="actuator[4].b_m" valueReference="1419" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.002"/>
    <Float64 name="actuator[4].N" valueReference="1420" description="Reducer ratio" causality="parameter" variability="fixed" min="0.001" start="60"/>
    <Float64 name="actuator[4].eta" valueReference="1421" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.001" start="0.85"/>
    <Float64 name="actuator[4].p_relief" valueReference="1423" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    <Float64 name="actuator[4].dp_relief" valueReference="1424" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    <Float64 name="actuator[4].dp_makeup" valueReference="1425" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    <Float64 name="actuator[4].omega_s" valueReference="1426" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    <Float64 name="actuator[4].tau_coulomb" valueReference="1460" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[4].tau_stiction" valueReference="1461" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[4].omega_stribeck" valueReference="1462" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    <Float64 name="actuator[4].omega_stick" valueReference="1465" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    <Float64 name="actuator[4].seal_friction" valueReference="1463" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    <Float64 name="actuator[4].underlap" valueReference="1464" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    <Float64 name="actuator[5].tau_v" valueReference="1510" description="Spool time constant" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="1e-6" start="0.01"/>
    <Float64 name="actuator[5].deadband" valueReference="1511" description="Valve deadband, half width as a fraction of full command" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0" start="0.015"/>
    <Float64 name="actuator[5].Q_N" valueReference="1512" description="Rated valve flow at the rated pressure drop (both lands)" causality="parameter" variability="fixed" unit="m3/s" displayUnit="L/min" min="1e-9" start="3.3333333333333335e-5"/>
    <Float64 name="actuator[5].dp_N" valueReference="1513" description="Rated valve pressure drop (both lands)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="7000000"/>
    <Float64 name="actuator[5].p_tank" valueReference="1522" description="Tank pressure (absolute)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" start="300000"/>
    <Float64 name="actuator[5].V_t" valueReference="1514" description="Trapped oil volume of both chambers and their lines" causality="parameter" variability="fixed" unit="m3" displayUnit="L" min="1e-9" start="0.0002"/>
    <Float64 name="actuator[5].beta" valueReference="1515" description="Oil bulk modulus at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1400000000"/>
    <Float64 name="actuator[5].C_tm" valueReference="1516" description="Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="m3/(s.Pa)" min="0" start="1e-12"/>
    <Float64 name="actuator[5].D_m" valueReference="1517" description="Motor displacement" causality="parameter" variability="fixed" unit="m3/rad" displayUnit="cm3/rev" min="1e-12" start="6.366197723675813e-5"/>
    <Float64 name="actuator[5].J_m" valueReference="1518" description="Motor inertia" causality="parameter" variability="fixed" unit="kg.m2" min="1e-9" start="0.02"/>
    <Float64 name="actuator[5].b_m" valueReference="1519" description="Motor viscous friction at 40 °C (the oil temperature moves it)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="0.5"/>
    <Float64 name="actuator[5].N" valueReference="1520" description="Reducer ratio" causality="parameter" variability="fixed" min="0.001" start="1"/>
    <Float64 name="actuator[5].eta" valueReference="1521" description="Reducer efficiency (either direction of power flow)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="0.001" start="0.85"/>
    <Float64 name="actuator[5].p_relief" valueReference="1523" description="Cross-port relief valve setting (load pressure at which it cracks)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="24000000"/>
    <Float64 name="actuator[5].dp_relief" valueReference="1524" description="Pressure rise above the relief setting that passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="1000000"/>
    <Float64 name="actuator[5].dp_makeup" valueReference="1525" description="Chamber pressure below tank at which a make-up check valve passes the rated flow" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="1" start="200000"/>
    <Float64 name="actuator[5].omega_s" valueReference="1526" description="Velocity over which the reducer's mesh friction is regularised (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.002"/>
    <Float64 name="actuator[5].tau_coulomb" valueReference="1560" description="Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[5].tau_stiction" valueReference="1561" description="Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="N.m" min="-1" start="-1"/>
    <Float64 name="actuator[5].omega_stribeck" valueReference="1562" description="Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.01"/>
    <Float64 name="actuator[5].omega_stick" valueReference="1565" description="Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there" causality="parameter" variability="fixed" unit="rad/s" displayUnit="deg/s" min="1e-9" start="0.0001"/>
    <Float64 name="actuator[5].seal_friction" valueReference="1563" description="Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.5" start="-1"/>
    <Float64 name="actuator[5].underlap" valueReference="1564" description="Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="1" displayUnit="%" min="-1" max="0.2" start="-1"/>
    <Float64 name="servo[1].K_v" valueReference="1130" description="Position-loop velocity gain" causality="parameter" variability="tunable" unit="1/s" min="0" max="1000" start="8"/>
    <Float64 name="servo[1].T_i" valueReference="1131" description="Integral time (0: proportional only)" causality="parameter" variability="tunable" unit="s" min="0" start="0.25"/>
    <Float64 name="servo[1].feedforward" valueReference="1132" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable" unit="1" min="0" max="10" start="1"/>
    <Float64 name="servo[1].velocity_damping" valueReference="1133" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable" unit="s" min="0" max="100" start="0"/>
    <Boolean name="servo[1].deadband_compensation" valueReference="1134" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable" start="true"/>
    <Float64 name="servo[1].encoder_resolution" valueReference="1135" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    <Float64 name="servo[1].deadband_belief" valueReference="1136" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable" unit="1" min="-1" max="3" start="-1"/>
    <Float64 name="servo[1].design_supply" valueReference="1137" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    <Float64 name="servo[1].sample_period" valueReference="1138" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    <Float64 name="servo[2].K_v" valueReference="1230" description="Position-loop velocity gain" causality="parameter" variability="tunable" unit="1/s" min="0" max="1000" start="8"/>
    <Float64 name="servo[2].T_i" valueReference="1231" description="Integral time (0: proportional only)" causality="parameter" variability="tunable" unit="s" min="0" start="0.25"/>
    <Float64 name="servo[2].feedforward" valueReference="1232" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable" unit="1" min="0" max="10" start="1"/>
    <Float64 name="servo[2].velocity_damping" valueReference="1233" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable" unit="s" min="0" max="100" start="0"/>
    <Boolean name="servo[2].deadband_compensation" valueReference="1234" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable" start="true"/>
    <Float64 name="servo[2].encoder_resolution" valueReference="1235" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    <Float64 name="servo[2].deadband_belief" valueReference="1236" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable" unit="1" min="-1" max="3" start="-1"/>
    <Float64 name="servo[2].design_supply" valueReference="1237" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    <Float64 name="servo[2].sample_period" valueReference="1238" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    <Float64 name="servo[3].K_v" valueReference="1330" description="Position-loop velocity gain" causality="parameter" variability="tunable" unit="1/s" min="0" max="1000" start="8"/>
    <Float64 name="servo[3].T_i" valueReference="1331" description="Integral time (0: proportional only)" causality="parameter" variability="tunable" unit="s" min="0" start="0.25"/>
    <Float64 name="servo[3].feedforward" valueReference="1332" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable" unit="1" min="0" max="10" start="1"/>
    <Float64 name="servo[3].velocity_damping" valueReference="1333" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable" unit="s" min="0" max="100" start="0"/>
    <Boolean name="servo[3].deadband_compensation" valueReference="1334" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable" start="true"/>
    <Float64 name="servo[3].encoder_resolution" valueReference="1335" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    <Float64 name="servo[3].deadband_belief" valueReference="1336" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable" unit="1" min="-1" max="3" start="-1"/>
    <Float64 name="servo[3].design_supply" valueReference="1337" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    <Float64 name="servo[3].sample_period" valueReference="1338" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    <Float64 name="servo[4].K_v" valueReference="1430" description="Position-loop velocity gain" causality="parameter" variability="tunable" unit="1/s" min="0" max="1000" start="8"/>
    <Float64 name="servo[4].T_i" valueReference="1431" description="Integral time (0: proportional only)" causality="parameter" variability="tunable" unit="s" min="0" start="0.25"/>
    <Float64 name="servo[4].feedforward" valueReference="1432" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable" unit="1" min="0" max="10" start="1"/>
    <Float64 name="servo[4].velocity_damping" valueReference="1433" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable" unit="s" min="0" max="100" start="0"/>
    <Boolean name="servo[4].deadband_compensation" valueReference="1434" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable" start="true"/>
    <Float64 name="servo[4].encoder_resolution" valueReference="1435" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    <Float64 name="servo[4].deadband_belief" valueReference="1436" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable" unit="1" min="-1" max="3" start="-1"/>
    <Float64 name="servo[4].design_supply" valueReference="1437" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    <Float64 name="servo[4].sample_period" valueReference="1438" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    <Float64 name="servo[5].K_v" valueReference="1530" description="Position-loop velocity gain" causality="parameter" variability="tunable" unit="1/s" min="0" max="1000" start="8"/>
    <Float64 name="servo[5].T_i" valueReference="1531" description="Integral time (0: proportional only)" causality="parameter" variability="tunable" unit="s" min="0" start="0.25"/>
    <Float64 name="servo[5].feedforward" valueReference="1532" description="Velocity feed-forward relative to the nominal flow gain" causality="parameter" variability="tunable" unit="1" min="0" max="10" start="1"/>
    <Float64 name="servo[5].velocity_damping" valueReference="1533" description="Motor-velocity damping gain relative to the proportional gain" causality="parameter" variability="tunable" unit="s" min="0" max="100" start="0"/>
    <Boolean name="servo[5].deadband_compensation" valueReference="1534" description="Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)" causality="parameter" variability="tunable" start="true"/>
    <Float64 name="servo[5].encoder_resolution" valueReference="1535" description="Encoder step, link-referred (0: ideal; negative: the value of `preset`)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-1" max="0.01" start="-1"/>
    <Float64 name="servo[5].deadband_belief" valueReference="1536" description="The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)" causality="parameter" variability="tunable" unit="1" min="-1" max="3" start="-1"/>
    <Float64 name="servo[5].design_supply" valueReference="1537" description="Supply pressure the gains are designed for (0: the supply at initialisation)" causality="parameter" variability="fixed" unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    <Float64 name="servo[5].sample_period" valueReference="1538" description="Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)" causality="parameter" variability="fixed" unit="s" displayUnit="ms" min="0" max="0.1" start="0"/>
    <Float64 name="robot.mass.link2" valueReference="40" description="Mass of the element" causality="parameter" variability="fixed" unit="kg" min="0" start="18"/>
    <Float64 name="robot.mass_position.link2" valueReference="50" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.675"/>
    <Float64 name="robot.mass.J3_actuator" valueReference="41" description="Mass of the element" causality="parameter" variability="fixed" unit="kg" min="0" start="15"/>
    <Float64 name="robot.mass_position.J3_actuator" valueReference="51" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="1.5"/>
    <Float64 name="robot.mass.link3" valueReference="42" description="Mass of the element" causality="parameter" variability="fixed" unit="kg" min="0" start="15"/>
    <Float64 name="robot.mass_position.link3" valueReference="52" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.7424999999999999"/>
    <Float64 name="robot.mass.J4_actuator" valueReference="43" description="Mass of the element" causality="parameter" variability="fixed" unit="kg" min="0" start="8"/>
    <Float64 name="robot.mass_position.J4_actuator" valueReference="53" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="1.5"/>
    <Float64 name="robot.mass.J5_motor" valueReference="44" description="Mass of the element" causality="parameter" variability="fixed" unit="kg" min="0" start="5"/>
    <Float64 name="robot.mass_position.J5_motor" valueReference="54" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0"/>
    <Float64 name="robot.mass.drill" valueReference="45" description="Mass of the element" causality="parameter" variability="fixed" unit="kg" min="0" start="13"/>
    <Float64 name="robot.mass_position.drill" valueReference="55" description="Centre of mass along its body's x axis" causality="parameter" variability="fixed" unit="m" displayUnit="mm" start="0.1"/>
    <Float64 name="F_tool.x" valueReference="200" description="Force on the tool (world frame)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" min="-100000" max="100000" start="0"/>
    <Float64 name="F_tool.y" valueReference="201" description="Force on the tool (world frame)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" min="-100000" max="100000" start="0"/>
    <Float64 name="F_tool.z" valueReference="202" description="Force on the tool (world frame)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" min="-100000" max="100000" start="0"/>
    <Float64 name="q_target" valueReference="1073742034" description="Joint target for trajectory = 0" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" displayUnit="deg" start="0.07653731468482425 0.6151234736580986 1.2550901880134697 0.0800862503897926 -1.2722825949086978"><Dimension start="5"/></Float64>
    <Float64 name="tcp_target.x" valueReference="220" description="TCP target for trajectory = 1 (drill along +X)" causality="input" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" start="2.656"/>
    <Float64 name="tcp_target.y" valueReference="221" description="TCP target for trajectory = 1 (drill along +X)" causality="input" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" start="0.15"/>
    <Float64 name="tcp_target.z" valueReference="222" description="TCP target for trajectory = 1 (drill along +X)" causality="input" variability="continuous" intermediateUpdate="true" unit="m" displayUnit="mm" start="0.389"/>
    <Float64 name="p_supply" valueReference="230" description="Supply pressure of the power unit" causality="input" variability="continuous" intermediateUpdate="true" unit="Pa" displayUnit="MPa" min="0" max="100000000" start="21000000"/>
    <Float64 name="temperature" valueReference="231" description="Structure temperature (joint stiffness drift)" causality="input" variability="continuous" intermediateUpdate="true" unit="K" displayUnit="degC" min="200" max="400" start="293.15"/>
    <Float64 name="tlm.c" valueReference="240" description="Wave variable arriving at the tool's transmission-line (TLM) port from the line's other end: the port pushes back along −X with F = c + Z_c·v_tcp.x, computed at every internal step (0 with tlm.Zc = 0: no port)" causality="input" variability="continuous" intermediateUpdate="true" unit="N" min="-1000000" max="1000000" start="0"/>
    <Float64 name="tlm.Zc" valueReference="241" description="Characteristic impedance Z_c of the TLM port's line (0: no port)" causality="input" variability="continuous" intermediateUpdate="true" unit="N.s/m" min="0" max="100000000" start="0"/>
    <Float64 name="tcp_velocity.x" valueReference="312" description="TCP velocity J(q)·q̇" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="tcp_velocity.y" valueReference="313" description="TCP velocity J(q)·q̇" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="tcp_velocity.z" valueReference="314" description="TCP velocity J(q)·q̇" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="tlm.F" valueReference="316" description="Force of the TLM port on the tool, c + Z_c·tcp_velocity.x, pushing along −X (at the communication point)" causality="output" variability="continuous" intermediateUpdate="true" unit="N"/>
    <Float64 name="tlm.wave" valueReference="317" description="Wave variable the TLM port sends to the line's other end (its tlm.c there): c + 2·Z_c·v with v the tool's mean velocity along X over the last step; before the first step and in Model Exchange Z_c·tcp_velocity.x, the wave of an unloaded line (couple TLM in Co-Simulation)" causality="output" variability="continuous" intermediateUpdate="true" unit="N"/>
    <Float64 name="tcp.x" valueReference="300" description="Actual TCP position" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp.y" valueReference="301" description="Actual TCP position" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp.z" valueReference="302" description="Actual TCP position" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_ref.x" valueReference="303" description="TCP of an ideal rigid robot at the desired joint angles" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_ref.y" valueReference="304" description="TCP of an ideal rigid robot at the desired joint angles" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_ref.z" valueReference="305" description="TCP of an ideal rigid robot at the desired joint angles" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_error.x" valueReference="306" description="tcp − tcp_ref" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_error.y" valueReference="307" description="tcp − tcp_ref" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_error.z" valueReference="308" description="tcp − tcp_ref" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_error_max.x" valueReference="309" description="Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_error_max.y" valueReference="310" description="Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="tcp_error_max.z" valueReference="311" description="Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Length" unit="m" displayUnit="mm"/>
    <Float64 name="q" valueReference="1073742145" description="Link angle" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Angle" unit="rad" displayUnit="deg"><Dimension start="5"/></Float64>
    <Float64 name="theta" valueReference="1073742155" description="Motor-side angle, link-referred" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Angle" unit="rad" displayUnit="deg"><Dimension start="5"/></Float64>
    <Float64 name="deflection" valueReference="1073742165" description="Joint deflection θ − q" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Angle" unit="rad" displayUnit="deg"><Dimension start="5"/></Float64>
    <Float64 name="tau_gravity" valueReference="1073742175" description="Gravity torque g(q) at the joint" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Torque" unit="N.m" displayUnit="kN.m"><Dimension start="5"/></Float64>
    <Float64 name="comp_angle" valueReference="1073742185" description="Compensation angle added to the command" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Angle" unit="rad" displayUnit="deg"><Dimension start="5"/></Float64>
    <Float64 name="spool" valueReference="1073742195" description="Valve spool position (0 with ideal actuators)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Fraction" unit="1" displayUnit="%"><Dimension start="5"/></Float64>
    <Float64 name="p_load" valueReference="1073742205" description="Load pressure p_A − p_B (0 with ideal actuators)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Pressure" unit="Pa" displayUnit="MPa"><Dimension start="5"/></Float64>
    <Float64 name="p_A" valueReference="1073742265" description="Chamber A pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Pressure" unit="Pa" displayUnit="MPa"><Dimension start="5"/></Float64>
    <Float64 name="p_B" valueReference="1073742275" description="Chamber B pressure, absolute (0 with ideal actuators)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Pressure" unit="Pa" displayUnit="MPa"><Dimension start="5"/></Float64>
    <Float64 name="theta_cmd" valueReference="1073742225" description="Motor-side set-point" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Angle" unit="rad" displayUnit="deg"><Dimension start="5"/></Float64>
    <Float64 name="theta_d" valueReference="1073742235" description="Desired link angle" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Angle" unit="rad" displayUnit="deg"><Dimension start="5"/></Float64>
    <Float64 name="Q_supply" valueReference="390" description="Flow drawn from the supply (negative: pushed back into it)" causality="output" variability="continuous" intermediateUpdate="true" unit="m3/s" displayUnit="L/min"/>
    <Float64 name="Q_return" valueReference="392" description="Flow returned to the tank (negative: drawn from it by the make-up valves)" causality="output" variability="continuous" intermediateUpdate="true" unit="m3/s" displayUnit="L/min"/>
    <Float64 name="energy.supplied" valueReference="460" description="Energy drawn from the supply, p_s·Q_supply − p_t·Q_return (with ideal actuators: their drive)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.external" valueReference="461" description="Work of the tool force on the arm" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.input_steps" valueReference="462" description="Work of input steps on the joint springs (stiffness change with temperature; jumps of the ideal actuators' command)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.throttling" valueReference="463" description="Loss across the valve lands" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.leakage" valueReference="464" description="Loss by the motors' cross-port leakage" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.relief" valueReference="465" description="Loss in the cross-port relief valves" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.makeup" valueReference="466" description="Loss in the make-up check valves" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.reducer_friction" valueReference="467" description="Loss by the reducers' mesh friction" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.motor_viscous" valueReference="468" description="Loss by the motors' viscous friction" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.joint_damping" valueReference="469" description="Loss in the joint dampers (in contact only, with backlash)" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.end_stops" valueReference="470" description="Loss in the end stops" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.friction" valueReference="476" description="Loss by dry friction: the motors' Coulomb, Stribeck and seal friction and the joints' bearing friction" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.kinetic" valueReference="471" description="Kinetic energy of the arm and the motors" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.potential" valueReference="472" description="Potential energy of the arm in gravity" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.elastic" valueReference="473" description="Energy in the joint springs and end stops" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.oil" valueReference="474" description="Compression energy of the oil" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Float64 name="energy.balance" valueReference="475" description="supplied + external + input_steps − losses − (stored − stored at the start): zero up to the integration's accuracy" causality="output" variability="continuous" intermediateUpdate="true" declaredType="Energy" unit="J" displayUnit="kJ"/>
    <Int32 name="friction_mode[1]" valueReference="431" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete"/>
    <Int32 name="encoder_count[1]" valueReference="481" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete"/>
    <Int32 name="friction_mode[2]" valueReference="432" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete"/>
    <Int32 name="encoder_count[2]" valueReference="482" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete"/>
    <Int32 name="friction_mode[3]" valueReference="433" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete"/>
    <Int32 name="encoder_count[3]" valueReference="483" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete"/>
    <Int32 name="friction_mode[4]" valueReference="434" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete"/>
    <Int32 name="encoder_count[4]" valueReference="484" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete"/>
    <Int32 name="friction_mode[5]" valueReference="435" description="The motor's dry-friction mode: 0 none (no dry friction, or hydraulics off), 1 stuck, 2 sliding forward, 3 sliding backward" causality="output" variability="discrete"/>
    <Int32 name="encoder_count[5]" valueReference="485" description="The count the servo's encoder reads (its angle is this times servo.encoder_resolution; 0 with an ideal encoder)" causality="output" variability="discrete"/>
    <Int32 name="bearing_mode" valueReference="1073742335" description="The joint bearing's dry-friction mode: 0 none (no bearing friction), 1 stuck (the link held), 2 sliding forward, 3 sliding backward" causality="output" variability="discrete"><Dimension start="5"/></Int32>
    <Float64 name="event.J1.friction" valueReference="491" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous"/>
    <Float64 name="event.J2.friction" valueReference="492" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous"/>
    <Float64 name="event.J3.friction" valueReference="493" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous"/>
    <Float64 name="event.J4.friction" valueReference="494" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous"/>
    <Float64 name="event.J5.friction" valueReference="495" description="Event indicator of the motor's friction mode: sliding, its speed in the mode's direction (rad/s); stuck, the breakaway level less |drive| (N.m at the motor); 1 without dry friction" causality="local" variability="continuous"/>
    <Float64 name="event.J1.encoder" valueReference="496" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous" unit="rad"/>
    <Float64 name="event.J2.encoder" valueReference="497" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous" unit="rad"/>
    <Float64 name="event.J3.encoder" valueReference="498" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous" unit="rad"/>
    <Float64 name="event.J4.encoder" valueReference="499" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous" unit="rad"/>
    <Float64 name="event.J5.encoder" valueReference="500" description="Event indicator of the encoder's count: the distance of the motor-side angle to the nearer edge of the count it reads; 1 with an ideal encoder" causality="local" variability="continuous" unit="rad"/>
    <Float64 name="event.J1.bearing" valueReference="501" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous"/>
    <Float64 name="event.J2.bearing" valueReference="502" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous"/>
    <Float64 name="event.J3.bearing" valueReference="503" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous"/>
    <Float64 name="event.J4.bearing" valueReference="504" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous"/>
    <Float64 name="event.J5.bearing" valueReference="505" description="Event indicator of the joint bearing's friction mode: sliding, the link's rate in the mode's direction (rad/s); stuck, the breakaway level less the torque it holds (N.m); 1 without bearing friction" causality="local" variability="continuous"/>
    <Int32 name="solver.steps" valueReference="420" description="Integration steps accepted in the last doStep" causality="output" variability="discrete"/>
    <Int32 name="solver.rejected" valueReference="421" description="Integration steps rejected by the error control in the last doStep" causality="output" variability="discrete"/>
    <Float64 name="solver.min_step" valueReference="422" description="Smallest accepted integration step in the last doStep (0 before the first)" causality="output" variability="continuous" intermediateUpdate="true" unit="s" displayUnit="ms"/>
    <Float64 name="solver.step_size" valueReference="423" description="The step the error control proposes next (carried into the next doStep; 0 = estimated anew)" causality="output" variability="continuous" intermediateUpdate="true" unit="s" displayUnit="ms"/>
    <Int32 name="solver.total_steps" valueReference="424" description="Integration steps accepted since the start" causality="output" variability="discrete"/>
    <Boolean name="command_valid" valueReference="391" description="False while an external target is unreachable and the last valid command is held" causality="output" variability="discrete"/>
    <Float64 name="x.q[1]" valueReference="3000" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.q[1])" valueReference="3100" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3000"/>
    <Float64 name="x.q[2]" valueReference="3001" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.q[2])" valueReference="3101" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3001"/>
    <Float64 name="x.q[3]" valueReference="3002" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.q[3])" valueReference="3102" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3002"/>
    <Float64 name="x.q[4]" valueReference="3003" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.q[4])" valueReference="3103" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3003"/>
    <Float64 name="x.q[5]" valueReference="3004" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.q[5])" valueReference="3104" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3004"/>
    <Float64 name="x.qd[1]" valueReference="3005" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.qd[1])" valueReference="3105" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3005"/>
    <Float64 name="x.qd[2]" valueReference="3006" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.qd[2])" valueReference="3106" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3006"/>
    <Float64 name="x.qd[3]" valueReference="3007" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.qd[3])" valueReference="3107" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3007"/>
    <Float64 name="x.qd[4]" valueReference="3008" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.qd[4])" valueReference="3108" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3008"/>
    <Float64 name="x.qd[5]" valueReference="3009" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.qd[5])" valueReference="3109" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3009"/>
    <Float64 name="x.spool[1]" valueReference="3010" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="der(x.spool[1])" valueReference="3110" description="Its time derivative" causality="local" variability="continuous" unit="1/s" derivative="3010"/>
    <Float64 name="x.p_A[1]" valueReference="3011" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_A[1])" valueReference="3111" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3011"/>
    <Float64 name="x.p_B[1]" valueReference="3012" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_B[1])" valueReference="3112" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3012"/>
    <Float64 name="x.omega[1]" valueReference="3013" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.omega[1])" valueReference="3113" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3013"/>
    <Float64 name="x.theta[1]" valueReference="3014" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.theta[1])" valueReference="3114" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3014"/>
    <Float64 name="x.servo_integral[1]" valueReference="3015" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous"/>
    <Float64 name="der(x.servo_integral[1])" valueReference="3115" description="Its time derivative" causality="local" variability="continuous" derivative="3015"/>
    <Float64 name="x.spool[2]" valueReference="3016" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="der(x.spool[2])" valueReference="3116" description="Its time derivative" causality="local" variability="continuous" unit="1/s" derivative="3016"/>
    <Float64 name="x.p_A[2]" valueReference="3017" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_A[2])" valueReference="3117" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3017"/>
    <Float64 name="x.p_B[2]" valueReference="3018" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_B[2])" valueReference="3118" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3018"/>
    <Float64 name="x.omega[2]" valueReference="3019" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.omega[2])" valueReference="3119" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3019"/>
    <Float64 name="x.theta[2]" valueReference="3020" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.theta[2])" valueReference="3120" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3020"/>
    <Float64 name="x.servo_integral[2]" valueReference="3021" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous"/>
    <Float64 name="der(x.servo_integral[2])" valueReference="3121" description="Its time derivative" causality="local" variability="continuous" derivative="3021"/>
    <Float64 name="x.spool[3]" valueReference="3022" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="der(x.spool[3])" valueReference="3122" description="Its time derivative" causality="local" variability="continuous" unit="1/s" derivative="3022"/>
    <Float64 name="x.p_A[3]" valueReference="3023" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_A[3])" valueReference="3123" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3023"/>
    <Float64 name="x.p_B[3]" valueReference="3024" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_B[3])" valueReference="3124" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3024"/>
    <Float64 name="x.omega[3]" valueReference="3025" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.omega[3])" valueReference="3125" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3025"/>
    <Float64 name="x.theta[3]" valueReference="3026" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.theta[3])" valueReference="3126" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3026"/>
    <Float64 name="x.servo_integral[3]" valueReference="3027" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous"/>
    <Float64 name="der(x.servo_integral[3])" valueReference="3127" description="Its time derivative" causality="local" variability="continuous" derivative="3027"/>
    <Float64 name="x.spool[4]" valueReference="3028" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="der(x.spool[4])" valueReference="3128" description="Its time derivative" causality="local" variability="continuous" unit="1/s" derivative="3028"/>
    <Float64 name="x.p_A[4]" valueReference="3029" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_A[4])" valueReference="3129" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3029"/>
    <Float64 name="x.p_B[4]" valueReference="3030" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_B[4])" valueReference="3130" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3030"/>
    <Float64 name="x.omega[4]" valueReference="3031" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.omega[4])" valueReference="3131" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3031"/>
    <Float64 name="x.theta[4]" valueReference="3032" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.theta[4])" valueReference="3132" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3032"/>
    <Float64 name="x.servo_integral[4]" valueReference="3033" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous"/>
    <Float64 name="der(x.servo_integral[4])" valueReference="3133" description="Its time derivative" causality="local" variability="continuous" derivative="3033"/>
    <Float64 name="x.spool[5]" valueReference="3034" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="1" displayUnit="%"/>
    <Float64 name="der(x.spool[5])" valueReference="3134" description="Its time derivative" causality="local" variability="continuous" unit="1/s" derivative="3034"/>
    <Float64 name="x.p_A[5]" valueReference="3035" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_A[5])" valueReference="3135" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3035"/>
    <Float64 name="x.p_B[5]" valueReference="3036" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="der(x.p_B[5])" valueReference="3136" description="Its time derivative" causality="local" variability="continuous" unit="Pa/s" derivative="3036"/>
    <Float64 name="x.omega[5]" valueReference="3037" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="der(x.omega[5])" valueReference="3137" description="Its time derivative" causality="local" variability="continuous" unit="rad/s2" derivative="3037"/>
    <Float64 name="x.theta[5]" valueReference="3038" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="der(x.theta[5])" valueReference="3138" description="Its time derivative" causality="local" variability="continuous" unit="rad/s" derivative="3038"/>
    <Float64 name="x.servo_integral[5]" valueReference="3039" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous"/>
    <Float64 name="der(x.servo_integral[5])" valueReference="3139" description="Its time derivative" causality="local" variability="continuous" derivative="3039"/>
    <Float64 name="x.energy.supplied" valueReference="3040" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.supplied)" valueReference="3140" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3040"/>
    <Float64 name="x.energy.external" valueReference="3041" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.external)" valueReference="3141" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3041"/>
    <Float64 name="x.energy.throttling" valueReference="3042" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.throttling)" valueReference="3142" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3042"/>
    <Float64 name="x.energy.leakage" valueReference="3043" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.leakage)" valueReference="3143" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3043"/>
    <Float64 name="x.energy.relief" valueReference="3044" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.relief)" valueReference="3144" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3044"/>
    <Float64 name="x.energy.makeup" valueReference="3045" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.makeup)" valueReference="3145" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3045"/>
    <Float64 name="x.energy.reducer_friction" valueReference="3046" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.reducer_friction)" valueReference="3146" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3046"/>
    <Float64 name="x.energy.motor_viscous" valueReference="3047" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.motor_viscous)" valueReference="3147" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3047"/>
    <Float64 name="x.energy.joint_damping" valueReference="3048" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.joint_damping)" valueReference="3148" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3048"/>
    <Float64 name="x.energy.end_stops" valueReference="3049" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.end_stops)" valueReference="3149" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3049"/>
    <Float64 name="x.energy.friction" valueReference="3050" description="Continuous state of Model Exchange (the host sets it through SetContinuousStates)" causality="local" variability="continuous" unit="J" displayUnit="kJ"/>
    <Float64 name="der(x.energy.friction)" valueReference="3150" description="Its time derivative" causality="local" variability="continuous" unit="W" derivative="3050"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="312" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="313" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="314" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="316" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="317" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="300" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="301" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="302" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="303" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="304" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="305" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="306" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="307" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="308" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="309" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="310" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="311" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="1073742145" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="1073742155" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="1073742165" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="1073742175" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="1073742185" dependencies="200 201 202 220 221 222 230 231 240 241 1073742034"/>
    <Output valueReference="1073742195" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="1073742205" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="1073742265" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="1073742275" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="1073742225" dependencies="200 201 202 220 221 222 230 231 240 241 1073742034"/>
    <Output valueReference="1073742235" dependencies="200 201 202 220 221 222 230 231 240 241 1073742034"/>
    <Output valueReference="390" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="392" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="460" dependencies="3040"/>
    <Output valueReference="461" dependencies="3041"/>
    <Output valueReference="462" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="463" dependencies="3042"/>
    <Output valueReference="464" dependencies="3043"/>
    <Output valueReference="465" dependencies="3044"/>
    <Output valueReference="466" dependencies="3045"/>
    <Output valueReference="467" dependencies="3046"/>
    <Output valueReference="468" dependencies="3047"/>
    <Output valueReference="469" dependencies="3048"/>
    <Output valueReference="470" dependencies="3049"/>
    <Output valueReference="476" dependencies="3050"/>
    <Output valueReference="471" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="472" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="473" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <Output valueReference="474" dependencies="3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039"/>
    <Output valueReference="475" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 3040 3041 3042 3043 3044 3045 3046 3047 3048 3049 3050 1073742034"/>
    <Output valueReference="431" dependencies=""/>
    <Output valueReference="481" dependencies=""/>
    <Output valueReference="432" dependencies=""/>
    <Output valueReference="482" dependencies=""/>
    <Output valueReference="433" dependencies=""/>
    <Output valueReference="483" dependencies=""/>
    <Output valueReference="434" dependencies=""/>
    <Output valueReference="484" dependencies=""/>
    <Output valueReference="435" dependencies=""/>
    <Output valueReference="485" dependencies=""/>
    <Output valueReference="1073742335" dependencies=""/>
    <Output valueReference="420" dependencies=""/>
    <Output valueReference="421" dependencies=""/>
    <Output valueReference="422" dependencies=""/>
    <Output valueReference="423" dependencies=""/>
    <Output valueReference="424" dependencies=""/>
    <Output valueReference="391" dependencies="200 201 202 220 221 222 230 231 240 241 1073742034"/>
    <ContinuousStateDerivative valueReference="3100" dependencies="3005"/>
    <ContinuousStateDerivative valueReference="3101" dependencies="3006"/>
    <ContinuousStateDerivative valueReference="3102" dependencies="3007"/>
    <ContinuousStateDerivative valueReference="3103" dependencies="3008"/>
    <ContinuousStateDerivative valueReference="3104" dependencies="3009"/>
    <ContinuousStateDerivative valueReference="3105" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3013 3014 3019 3020 3025 3026 3031 3032 3037 3038 1073742034"/>
    <ContinuousStateDerivative valueReference="3106" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3013 3014 3019 3020 3025 3026 3031 3032 3037 3038 1073742034"/>
    <ContinuousStateDerivative valueReference="3107" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3013 3014 3019 3020 3025 3026 3031 3032 3037 3038 1073742034"/>
    <ContinuousStateDerivative valueReference="3108" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3013 3014 3019 3020 3025 3026 3031 3032 3037 3038 1073742034"/>
    <ContinuousStateDerivative valueReference="3109" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3013 3014 3019 3020 3025 3026 3031 3032 3037 3038 1073742034"/>
    <ContinuousStateDerivative valueReference="3110" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3005 3010 3011 3012 3013 3014 3015 1073742034"/>
    <ContinuousStateDerivative valueReference="3111" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3005 3010 3011 3012 3013 3014 3015 1073742034"/>
    <ContinuousStateDerivative valueReference="3112" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3005 3010 3011 3012 3013 3014 3015 1073742034"/>
    <ContinuousStateDerivative valueReference="3113" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3005 3010 3011 3012 3013 3014 3015 1073742034"/>
    <ContinuousStateDerivative valueReference="3114" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3005 3010 3011 3012 3013 3014 3015 1073742034"/>
    <ContinuousStateDerivative valueReference="3115" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3005 3010 3011 3012 3013 3014 3015 1073742034"/>
    <ContinuousStateDerivative valueReference="3116" dependencies="200 201 202 220 221 222 230 231 240 241 3001 3006 3016 3017 3018 3019 3020 3021 1073742034"/>
    <ContinuousStateDerivative valueReference="3117" dependencies="200 201 202 220 221 222 230 231 240 241 3001 3006 3016 3017 3018 3019 3020 3021 1073742034"/>
    <ContinuousStateDerivative valueReference="3118" dependencies="200 201 202 220 221 222 230 231 240 241 3001 3006 3016 3017 3018 3019 3020 3021 1073742034"/>
    <ContinuousStateDerivative valueReference="3119" dependencies="200 201 202 220 221 222 230 231 240 241 3001 3006 3016 3017 3018 3019 3020 3021 1073742034"/>
    <ContinuousStateDerivative valueReference="3120" dependencies="200 201 202 220 221 222 230 231 240 241 3001 3006 3016 3017 3018 3019 3020 3021 1073742034"/>
    <ContinuousStateDerivative valueReference="3121" dependencies="200 201 202 220 221 222 230 231 240 241 3001 3006 3016 3017 3018 3019 3020 3021 1073742034"/>
    <ContinuousStateDerivative valueReference="3122" dependencies="200 201 202 220 221 222 230 231 240 241 3002 3007 3022 3023 3024 3025 3026 3027 1073742034"/>
    <ContinuousStateDerivative valueReference="3123" dependencies="200 201 202 220 221 222 230 231 240 241 3002 3007 3022 3023 3024 3025 3026 3027 1073742034"/>
    <ContinuousStateDerivative valueReference="3124" dependencies="200 201 202 220 221 222 230 231 240 241 3002 3007 3022 3023 3024 3025 3026 3027 1073742034"/>
    <ContinuousStateDerivative valueReference="3125" dependencies="200 201 202 220 221 222 230 231 240 241 3002 3007 3022 3023 3024 3025 3026 3027 1073742034"/>
    <ContinuousStateDerivative valueReference="3126" dependencies="200 201 202 220 221 222 230 231 240 241 3002 3007 3022 3023 3024 3025 3026 3027 1073742034"/>
    <ContinuousStateDerivative valueReference="3127" dependencies="200 201 202 220 221 222 230 231 240 241 3002 3007 3022 3023 3024 3025 3026 3027 1073742034"/>
    <ContinuousStateDerivative valueReference="3128" dependencies="200 201 202 220 221 222 230 231 240 241 3003 3008 3028 3029 3030 3031 3032 3033 1073742034"/>
    <ContinuousStateDerivative valueReference="3129" dependencies="200 201 202 220 221 222 230 231 240 241 3003 3008 3028 3029 3030 3031 3032 3033 1073742034"/>
    <ContinuousStateDerivative valueReference="3130" dependencies="200 201 202 220 221 222 230 231 240 241 3003 3008 3028 3029 3030 3031 3032 3033 1073742034"/>
    <ContinuousStateDerivative valueReference="3131" dependencies="200 201 202 220 221 222 230 231 240 241 3003 3008 3028 3029 3030 3031 3032 3033 1073742034"/>
    <ContinuousStateDerivative valueReference="3132" dependencies="200 201 202 220 221 222 230 231 240 241 3003 3008 3028 3029 3030 3031 3032 3033 1073742034"/>
    <ContinuousStateDerivative valueReference="3133" dependencies="200 201 202 220 221 222 230 231 240 241 3003 3008 3028 3029 3030 3031 3032 3033 1073742034"/>
    <ContinuousStateDerivative valueReference="3134" dependencies="200 201 202 220 221 222 230 231 240 241 3004 3009 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3135" dependencies="200 201 202 220 221 222 230 231 240 241 3004 3009 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3136" dependencies="200 201 202 220 221 222 230 231 240 241 3004 3009 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3137" dependencies="200 201 202 220 221 222 230 231 240 241 3004 3009 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3138" dependencies="200 201 202 220 221 222 230 231 240 241 3004 3009 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3139" dependencies="200 201 202 220 221 222 230 231 240 241 3004 3009 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3140" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3141" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3142" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3143" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3144" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3145" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3146" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3147" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3148" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3149" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <ContinuousStateDerivative valueReference="3150" dependencies="200 201 202 220 221 222 230 231 240 241 3000 3001 3002 3003 3004 3005 3006 3007 3008 3009 3010 3011 3012 3013 3014 3015 3016 3017 3018 3019 3020 3021 3022 3023 3024 3025 3026 3027 3028 3029 3030 3031 3032 3033 3034 3035 3036 3037 3038 3039 1073742034"/>
    <InitialUnknown valueReference="312"/>
    <InitialUnknown valueReference="313"/>
    <InitialUnknown valueReference="314"/>
    <InitialUnknown valueReference="316"/>
    <InitialUnknown valueReference="317"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="1073742145"/>
    <InitialUnknown valueReference="1073742155"/>
    <InitialUnknown valueReference="1073742165"/>
    <InitialUnknown valueReference="1073742175"/>
    <InitialUnknown valueReference="1073742185"/>
    <InitialUnknown valueReference="1073742195"/>
    <InitialUnknown valueReference="1073742205"/>
    <InitialUnknown valueReference="1073742265"/>
    <InitialUnknown valueReference="1073742275"/>
    <InitialUnknown valueReference="1073742225"/>
    <InitialUnknown valueReference="1073742235"/>
    <InitialUnknown valueReference="390"/>
    <InitialUnknown valueReference="392"/>
    <InitialUnknown valueReference="460"/>
    <InitialUnknown valueReference="461"/>
    <InitialUnknown valueReference="462"/>
    <InitialUnknown valueReference="463"/>
    <InitialUnknown valueReference="464"/>
    <InitialUnknown valueReference="465"/>
    <InitialUnknown valueReference="466"/>
    <InitialUnknown valueReference="467"/>
    <InitialUnknown valueReference="468"/>
    <InitialUnknown valueReference="469"/>
    <InitialUnknown valueReference="470"/>
    <InitialUnknown valueReference="476"/>
    <InitialUnknown valueReference="471"/>
    <InitialUnknown valueReference="472"/>
    <InitialUnknown valueReference="473"/>
    <InitialUnknown valueReference="474"/>
    <InitialUnknown valueReference="475"/>
    <InitialUnknown valueReference="431"/>
    <InitialUnknown valueReference="481"/>
    <InitialUnknown valueReference="432"/>
    <InitialUnknown valueReference="482"/>
    <InitialUnknown valueReference="433"/>
    <InitialUnknown valueReference="483"/>
    <InitialUnknown valueReference="434"/>
    <InitialUnknown valueReference="484"/>
    <InitialUnknown valueReference="435"/>
    <InitialUnknown valueReference="485"/>
    <InitialUnknown valueReference="1073742335"/>
    <InitialUnknown valueReference="420"/>
    <InitialUnknown valueReference="421"/>
    <InitialUnknown valueReference="422"/>
    <InitialUnknown valueReference="423"/>
    <InitialUnknown valueReference="424"/>
    <InitialUnknown valueReference="391"/>
    <InitialUnknown valueReference="3000"/>
    <InitialUnknown valueReference="3100"/>
    <InitialUnknown valueReference="3001"/>
    <InitialUnknown valueReference="3101"/>
    <InitialUnknown valueReference="3002"/>
    <InitialUnknown valueReference="3102"/>
    <InitialUnknown valueReference="3003"/>
    <InitialUnknown valueReference="3103"/>
    <InitialUnknown valueReference="3004"/>
    <InitialUnknown valueReference="3104"/>
    <InitialUnknown valueReference="3005"/>
    <InitialUnknown valueReference="3105"/>
    <InitialUnknown valueReference="3006"/>
    <InitialUnknown valueReference="3106"/>
    <InitialUnknown valueReference="3007"/>
    <InitialUnknown valueReference="3107"/>
    <InitialUnknown valueReference="3008"/>
    <InitialUnknown valueReference="3108"/>
    <InitialUnknown valueReference="3009"/>
    <InitialUnknown valueReference="3109"/>
    <InitialUnknown valueReference="3010"/>
    <InitialUnknown valueReference="3110"/>
    <InitialUnknown valueReference="3011"/>
    <InitialUnknown valueReference="3111"/>
    <InitialUnknown valueReference="3012"/>
    <InitialUnknown valueReference="3112"/>
    <InitialUnknown valueReference="3013"/>
    <InitialUnknown valueReference="3113"/>
    <InitialUnknown valueReference="3014"/>
    <InitialUnknown valueReference="3114"/>
    <InitialUnknown valueReference="3015"/>
    <InitialUnknown valueReference="3115"/>
    <InitialUnknown valueReference="3016"/>
    <InitialUnknown valueReference="3116"/>
    <InitialUnknown valueReference="3017"/>
    <InitialUnknown valueReference="3117"/>
    <InitialUnknown valueReference="3018"/>
    <InitialUnknown valueReference="3118"/>
    <InitialUnknown valueReference="3019"/>
    <InitialUnknown valueReference="3119"/>
    <InitialUnknown valueReference="3020"/>
    <InitialUnknown valueReference="3120"/>
    <InitialUnknown valueReference="3021"/>
    <InitialUnknown valueReference="3121"/>
    <InitialUnknown valueReference="3022"/>
    <InitialUnknown valueReference="3122"/>
    <InitialUnknown valueReference="3023"/>
    <InitialUnknown valueReference="3123"/>
    <InitialUnknown valueReference="3024"/>
    <InitialUnknown valueReference="3124"/>
    <InitialUnknown valueReference="3025"/>
    <InitialUnknown valueReference="3125"/>
    <InitialUnknown valueReference="3026"/>
    <InitialUnknown valueReference="3126"/>
    <InitialUnknown valueReference="3027"/>
    <InitialUnknown valueReference="3127"/>
    <InitialUnknown valueReference="3028"/>
    <InitialUnknown valueReference="3128"/>
    <InitialUnknown valueReference="3029"/>
    <InitialUnknown valueReference="3129"/>
    <InitialUnknown valueReference="3030"/>
    <InitialUnknown valueReference="3130"/>
    <InitialUnknown valueReference="3031"/>
    <InitialUnknown valueReference="3131"/>
    <InitialUnknown valueReference="3032"/>
    <InitialUnknown valueReference="3132"/>
    <InitialUnknown valueReference="3033"/>
    <InitialUnknown valueReference="3133"/>
    <InitialUnknown valueReference="3034"/>
    <InitialUnknown valueReference="3134"/>
    <InitialUnknown valueReference="3035"/>
    <InitialUnknown valueReference="3135"/>
    <InitialUnknown valueReference="3036"/>
    <InitialUnknown valueReference="3136"/>
    <InitialUnknown valueReference="3037"/>
    <InitialUnknown valueReference="3137"/>
    <InitialUnknown valueReference="3038"/>
    <InitialUnknown valueReference="3138"/>
    <InitialUnknown valueReference="3039"/>
    <InitialUnknown valueReference="3139"/>
    <InitialUnknown valueReference="3040"/>
    <InitialUnknown valueReference="3140"/>
    <InitialUnknown valueReference="3041"/>
    <InitialUnknown valueReference="3141"/>
    <InitialUnknown valueReference="3042"/>
    <InitialUnknown valueReference="3142"/>
    <InitialUnknown valueReference="3043"/>
    <InitialUnknown valueReference="3143"/>
    <InitialUnknown valueReference="3044"/>
    <InitialUnknown valueReference="3144"/>
    <InitialUnknown valueReference="3045"/>
    <InitialUnknown valueReference="3145"/>
    <InitialUnknown valueReference="3046"/>
    <InitialUnknown valueReference="3146"/>
    <InitialUnknown valueReference="3047"/>
    <InitialUnknown valueReference="3147"/>
    <InitialUnknown valueReference="3048"/>
    <InitialUnknown valueReference="3148"/>
    <InitialUnknown valueReference="3049"/>
    <InitialUnknown valueReference="3149"/>
    <InitialUnknown valueReference="3050"/>
    <InitialUnknown valueReference="3150"/>
    <EventIndicator valueReference="491"/>
    <EventIndicator valueReference="492"/>
    <EventIndicator valueReference="493"/>
    <EventIndicator valueReference="494"/>
    <EventIndicator valueReference="495"/>
    <EventIndicator valueReference="496"/>
    <EventIndicator valueReference="497"/>
    <EventIndicator valueReference="498"/>
    <EventIndicator valueReference="499"/>
    <EventIndicator valueReference="500"/>
    <EventIndicator valueReference="501"/>
    <EventIndicator valueReference="502"/>
    <EventIndicator valueReference="503"/>
    <EventIndicator valueReference="504"/>
    <EventIndicator valueReference="505"/>
  </ModelStructure>
</fmiModelDescription>
