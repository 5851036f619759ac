<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UR5e_Dynamics" guid="{fab7aeaf-e603-8de0-8651-70a06b1a6087}" description="UR5e forward dynamics as a plant: joint state integrated under motor and external torques by error-controlled Dormand-Prince 5(4) (or fixed-step RK4)" version="0.1.0" generationTool="ur10e_fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="UR5e_Dynamics" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="UR5e_Dynamics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
  <DefaultExperiment startTime="0" stopTime="5" tolerance="0.00000001" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="tau[1]" valueReference="0" description="Motor torques" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="1" description="Motor torques" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="2" description="Motor torques" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="3" description="Motor torques" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="4" description="Motor torques" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="5" description="Motor torques" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[1]" valueReference="6" description="External joint torques (a collision, a push)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[2]" valueReference="7" description="External joint torques (a collision, a push)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[3]" valueReference="8" description="External joint torques (a collision, a push)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[4]" valueReference="9" description="External joint torques (a collision, a push)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[5]" valueReference="10" description="External joint torques (a collision, a push)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext[6]" valueReference="11" description="External joint torques (a collision, a push)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[1]" valueReference="12" description="Initial joint angles" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q0[2]" valueReference="13" description="Initial joint angles" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q0[3]" valueReference="14" description="Initial joint angles" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q0[4]" valueReference="15" description="Initial joint angles" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q0[5]" valueReference="16" description="Initial joint angles" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q0[6]" valueReference="17" description="Initial joint angles" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[1]" valueReference="18" description="Initial joint velocities" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[2]" valueReference="19" description="Initial joint velocities" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[3]" valueReference="20" description="Initial joint velocities" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[4]" valueReference="21" description="Initial joint velocities" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[5]" valueReference="22" description="Initial joint velocities" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd0[6]" valueReference="23" description="Initial joint velocities" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="24" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="25" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="26" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="27" description="Point-mass payload at the flange" causality="parameter" variability="tunable">
      <Real unit="kg" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[1]" valueReference="28" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[2]" valueReference="29" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[3]" valueReference="30" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[1]" valueReference="31" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[2]" valueReference="32" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[3]" valueReference="33" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[4]" valueReference="34" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[5]" valueReference="35" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[6]" valueReference="36" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[1]" valueReference="37" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[2]" valueReference="38" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[3]" valueReference="39" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[4]" valueReference="40" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[5]" valueReference="41" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[6]" valueReference="42" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.epsilon" valueReference="43" description="Joint speed scale of the tanh-smoothed Coulomb friction" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.000001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[1]" valueReference="44" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[2]" valueReference="45" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[3]" valueReference="46" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[4]" valueReference="47" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[5]" valueReference="48" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[6]" valueReference="49" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_model" valueReference="50" description="0 = the UR5e link inertias of its parameter table (the only inertia model of this robot)" causality="parameter" variability="fixed">
      <Integer min="0" max="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[1]" valueReference="51" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[2]" valueReference="52" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[3]" valueReference="53" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[4]" valueReference="54" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[5]" valueReference="55" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[6]" valueReference="56" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="step_max" valueReference="57" description="Largest integration substep (s): solver 0 never exceeds it, solver 1 splits a step h into ceil(h / step_max) equal RK4 substeps" causality="parameter" variability="fixed">
      <Real unit="s" min="0.000000001" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="58" description="Integration method: 0 = error-controlled Dormand-Prince 5(4) (default), 1 = fixed-step classic RK4" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="59" description="Relative tolerance of solver 0 when the master defines none in fmi2SetupExperiment (absolute: tolerance x 1 rad for angles, x 1 rad/s for speeds)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.000000000001" max="0.01" start="0.00000001"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="60" description="Joint angles (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="61" description="Joint angles (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="62" description="Joint angles (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="63" description="Joint angles (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="64" description="Joint angles (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="65" description="Joint angles (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="66" description="Joint velocities (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="67" description="Joint velocities (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="62"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="68" description="Joint velocities (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="63"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="69" description="Joint velocities (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="70" description="Joint velocities (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="71" description="Joint velocities (no direct feedthrough)" causality="output" variability="continuous">
      <Real unit="rad/s" derivative="66"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="72" description="Joint accelerations for the current state and inputs" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="67"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="73" description="Joint accelerations for the current state and inputs" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="68"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="74" description="Joint accelerations for the current state and inputs" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="69"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="75" description="Joint accelerations for the current state and inputs" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="70"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="76" description="Joint accelerations for the current state and inputs" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="77" description="Joint accelerations for the current state and inputs" causality="output" variability="continuous">
      <Real unit="rad/s2" derivative="72"/>
    </ScalarVariable>
    <ScalarVariable name="energy" valueReference="78" description="Kinetic plus potential energy (potential zero at base height)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="solver_steps" valueReference="79" description="Integration substeps of the last communication step (solver 0: accepted plus rejected trials)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="79" dependencies="61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="80" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="67" dependencies="67" dependenciesKind="constant"/>
      <Unknown index="68" dependencies="68" dependenciesKind="constant"/>
      <Unknown index="69" dependencies="69" dependenciesKind="constant"/>
      <Unknown index="70" dependencies="70" dependenciesKind="constant"/>
      <Unknown index="71" dependencies="71" dependenciesKind="constant"/>
      <Unknown index="72" dependencies="72" dependenciesKind="constant"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 61 62 63 64 65 66 67 68 69 70 71 72"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="61" dependencies="13 14 15 16 17 18"/>
      <Unknown index="62" dependencies="13 14 15 16 17 18"/>
      <Unknown index="63" dependencies="13 14 15 16 17 18"/>
      <Unknown index="64" dependencies="13 14 15 16 17 18"/>
      <Unknown index="65" dependencies="13 14 15 16 17 18"/>
      <Unknown index="66" dependencies="13 14 15 16 17 18"/>
      <Unknown index="67" dependencies="19 20 21 22 23 24"/>
      <Unknown index="68" dependencies="19 20 21 22 23 24"/>
      <Unknown index="69" dependencies="19 20 21 22 23 24"/>
      <Unknown index="70" dependencies="19 20 21 22 23 24"/>
      <Unknown index="71" dependencies="19 20 21 22 23 24"/>
      <Unknown index="72" dependencies="19 20 21 22 23 24"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="79" dependencies="13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 51 52 53 54 55 56 57"/>
      <Unknown index="80" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
