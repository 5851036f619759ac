<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UR10e_ComputedTorque" guid="{6f544f99-a980-8802-9b49-92bed0d1758c}" description="UR10e computed-torque controller with a PD outer loop and per-joint torque saturation" version="0.1.0" generationTool="ur10e_fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="UR10e_ComputedTorque" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="UR10e_ComputedTorque" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events: a collision detected or cleared, an IK target becoming unreachable or reachable again, entering or leaving a singular region."/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, and warnings about parameters (e.g. an unstable friction step)."/>
    <Category name="logStatusDiscard" description="Steps that return fmi2Discard (diverged or refused), with the state rolled back."/>
    <Category name="logStatusError" description="Calls that return fmi2Error: wrong state, unknown value reference, invalid value."/>
    <Category name="logStatusFatal" description="Internal failures that return fmi2Fatal."/>
    <Category name="logCalls" description="Every FMI function call with its main arguments."/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q_d[1]" valueReference="0" description="Desired joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[2]" valueReference="1" description="Desired joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[3]" valueReference="2" description="Desired joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[4]" valueReference="3" description="Desired joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[5]" valueReference="4" description="Desired joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[6]" valueReference="5" description="Desired joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[1]" valueReference="6" description="Desired joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[2]" valueReference="7" description="Desired joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[3]" valueReference="8" description="Desired joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[4]" valueReference="9" description="Desired joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[5]" valueReference="10" description="Desired joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[6]" valueReference="11" description="Desired joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[1]" valueReference="12" description="Desired joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[2]" valueReference="13" description="Desired joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[3]" valueReference="14" description="Desired joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[4]" valueReference="15" description="Desired joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[5]" valueReference="16" description="Desired joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[6]" valueReference="17" description="Desired joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="18" description="Measured joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="19" description="Measured joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="20" description="Measured joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="21" description="Measured joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="22" description="Measured joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="23" description="Measured joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="24" description="Measured joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="25" description="Measured joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="26" description="Measured joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="27" description="Measured joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="28" description="Measured joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="29" description="Measured joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[1]" valueReference="30" description="Proportional gains" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[2]" valueReference="31" description="Proportional gains" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[3]" valueReference="32" description="Proportional gains" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[4]" valueReference="33" description="Proportional gains" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[5]" valueReference="34" description="Proportional gains" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[6]" valueReference="35" description="Proportional gains" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Kv[1]" valueReference="36" description="Derivative gains" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="Kv[2]" valueReference="37" description="Derivative gains" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="Kv[3]" valueReference="38" description="Derivative gains" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="Kv[4]" valueReference="39" description="Derivative gains" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="Kv[5]" valueReference="40" description="Derivative gains" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="Kv[6]" valueReference="41" description="Derivative gains" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" max="10000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="42" description="Torque saturation of each joint (the UR10e joint sizes)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="1000000" start="330"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="43" description="Torque saturation of each joint (the UR10e joint sizes)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="1000000" start="330"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="44" description="Torque saturation of each joint (the UR10e joint sizes)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="1000000" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="45" description="Torque saturation of each joint (the UR10e joint sizes)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="1000000" start="56"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="46" description="Torque saturation of each joint (the UR10e joint sizes)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="1000000" start="56"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="47" description="Torque saturation of each joint (the UR10e joint sizes)" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="1000000" start="56"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="48" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="49" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="50" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="51" description="Point-mass payload at the flange" causality="parameter" variability="tunable">
      <Real unit="kg" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[1]" valueReference="52" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[2]" valueReference="53" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[3]" valueReference="54" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[1]" valueReference="55" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[2]" valueReference="56" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[3]" valueReference="57" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[4]" valueReference="58" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[5]" valueReference="59" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[6]" valueReference="60" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[1]" valueReference="61" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[2]" valueReference="62" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[3]" valueReference="63" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[4]" valueReference="64" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[5]" valueReference="65" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[6]" valueReference="66" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.epsilon" valueReference="67" description="Joint speed scale of the tanh-smoothed Coulomb friction" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.000001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[1]" valueReference="68" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[2]" valueReference="69" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[3]" valueReference="70" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[4]" valueReference="71" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[5]" valueReference="72" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[6]" valueReference="73" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_model" valueReference="74" description="0 = published UR10e link inertias, 1 = uniform-cylinder approximation (same masses and centres of mass)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[1]" valueReference="75" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[2]" valueReference="76" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[3]" valueReference="77" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[4]" valueReference="78" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[5]" valueReference="79" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[6]" valueReference="80" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="81" description="M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="82" description="M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="83" description="M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="84" description="M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="85" description="M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="86" description="M(q)(qdd_d + Kv e_dot + Kp e) + C(q, qd) qd + g(q) + friction(qd), e = q_d - q, clipped to [-tau_max, tau_max]" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
