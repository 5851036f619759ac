<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UR3e_InverseDynamics" guid="{e9c08825-3272-81ef-9c9c-9a8bc6443219}" description="UR3e inverse dynamics: joint torques for a motion by recursive Newton-Euler, with the mass matrix, Coriolis and gravity terms" version="0.1.0" generationTool="ur10e_fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="UR3e_InverseDynamics" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="UR3e_InverseDynamics" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <ScalarVariable name="q[1]" valueReference="0" description="Joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="Joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="Joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="Joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="Joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="Joint angles" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="6" description="Joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="7" description="Joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="8" description="Joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="9" description="Joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="10" description="Joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="11" description="Joint velocities" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="12" description="Joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="13" description="Joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="14" description="Joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="15" description="Joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="16" description="Joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="17" description="Joint accelerations" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="18" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="19" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="20" description="Gravity acceleration in the base frame" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="payload.mass" valueReference="21" description="Point-mass payload at the flange" causality="parameter" variability="tunable">
      <Real unit="kg" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[1]" valueReference="22" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[2]" valueReference="23" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="payload.com[3]" valueReference="24" description="Payload centre of mass in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[1]" valueReference="25" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[2]" valueReference="26" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[3]" valueReference="27" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[4]" valueReference="28" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[5]" valueReference="29" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.viscous[6]" valueReference="30" description="Viscous friction coefficient of each joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[1]" valueReference="31" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[2]" valueReference="32" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[3]" valueReference="33" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[4]" valueReference="34" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[5]" valueReference="35" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.coulomb[6]" valueReference="36" description="Coulomb friction torque of each joint, smoothed by tanh(qd / friction.epsilon)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.epsilon" valueReference="37" description="Joint speed scale of the tanh-smoothed Coulomb friction" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.000001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[1]" valueReference="38" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[2]" valueReference="39" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[3]" valueReference="40" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[4]" valueReference="41" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[5]" valueReference="42" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="friction.offset[6]" valueReference="43" description="Constant friction torque of each joint&apos;s drive, added to friction(qd) (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="inertia_model" valueReference="44" description="0 = the UR3e link inertias of its parameter table (the only inertia model of this robot)" causality="parameter" variability="fixed">
      <Integer min="0" max="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[1]" valueReference="45" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[2]" valueReference="46" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[3]" valueReference="47" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[4]" valueReference="48" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[5]" valueReference="49" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="armature[6]" valueReference="50" description="Reflected rotor inertia of each joint&apos;s drive, added to the diagonal of M (a calibration fits it)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="51" description="Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="52" description="Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="53" description="Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="54" description="Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="55" description="Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="56" description="Joint torques M(q) qdd + C(q, qd) qd + g(q) + friction(qd)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,1]" valueReference="57" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,2]" valueReference="58" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,3]" valueReference="59" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,4]" valueReference="60" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,5]" valueReference="61" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[1,6]" valueReference="62" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,1]" valueReference="63" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,2]" valueReference="64" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,3]" valueReference="65" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,4]" valueReference="66" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,5]" valueReference="67" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[2,6]" valueReference="68" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,1]" valueReference="69" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,2]" valueReference="70" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,3]" valueReference="71" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,4]" valueReference="72" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,5]" valueReference="73" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[3,6]" valueReference="74" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,1]" valueReference="75" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,2]" valueReference="76" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,3]" valueReference="77" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,4]" valueReference="78" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,5]" valueReference="79" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[4,6]" valueReference="80" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,1]" valueReference="81" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,2]" valueReference="82" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,3]" valueReference="83" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,4]" valueReference="84" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,5]" valueReference="85" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[5,6]" valueReference="86" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,1]" valueReference="87" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,2]" valueReference="88" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,3]" valueReference="89" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,4]" valueReference="90" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,5]" valueReference="91" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M[6,6]" valueReference="92" description="Joint-space inertia matrix M(q), symmetric positive definite" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="c[1]" valueReference="93" description="Coriolis and centrifugal torques C(q, qd) qd" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="c[2]" valueReference="94" description="Coriolis and centrifugal torques C(q, qd) qd" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="c[3]" valueReference="95" description="Coriolis and centrifugal torques C(q, qd) qd" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="c[4]" valueReference="96" description="Coriolis and centrifugal torques C(q, qd) qd" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="c[5]" valueReference="97" description="Coriolis and centrifugal torques C(q, qd) qd" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="c[6]" valueReference="98" description="Coriolis and centrifugal torques C(q, qd) qd" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[1]" valueReference="99" description="Gravity torques g(q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[2]" valueReference="100" description="Gravity torques g(q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[3]" valueReference="101" description="Gravity torques g(q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[4]" valueReference="102" description="Gravity torques g(q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[5]" valueReference="103" description="Gravity torques g(q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="g[6]" valueReference="104" description="Gravity torques g(q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="58" dependencies="2 3 4 5 6"/>
      <Unknown index="59" dependencies="2 3 4 5 6"/>
      <Unknown index="60" dependencies="2 3 4 5 6"/>
      <Unknown index="61" dependencies="2 3 4 5 6"/>
      <Unknown index="62" dependencies="2 3 4 5 6"/>
      <Unknown index="63" dependencies="2 3 4 5 6"/>
      <Unknown index="64" dependencies="2 3 4 5 6"/>
      <Unknown index="65" dependencies="3 4 5 6"/>
      <Unknown index="66" dependencies="3 4 5 6"/>
      <Unknown index="67" dependencies="3 4 5 6"/>
      <Unknown index="68" dependencies="3 4 5 6"/>
      <Unknown index="69" dependencies="3 4 5 6"/>
      <Unknown index="70" dependencies="2 3 4 5 6"/>
      <Unknown index="71" dependencies="3 4 5 6"/>
      <Unknown index="72" dependencies="4 5 6"/>
      <Unknown index="73" dependencies="4 5 6"/>
      <Unknown index="74" dependencies="4 5 6"/>
      <Unknown index="75" dependencies="4 5 6"/>
      <Unknown index="76" dependencies="2 3 4 5 6"/>
      <Unknown index="77" dependencies="3 4 5 6"/>
      <Unknown index="78" dependencies="4 5 6"/>
      <Unknown index="79" dependencies="5 6"/>
      <Unknown index="80" dependencies="5 6"/>
      <Unknown index="81" dependencies="5 6"/>
      <Unknown index="82" dependencies="2 3 4 5 6"/>
      <Unknown index="83" dependencies="3 4 5 6"/>
      <Unknown index="84" dependencies="4 5 6"/>
      <Unknown index="85" dependencies="5 6"/>
      <Unknown index="86" dependencies="6"/>
      <Unknown index="87" dependencies="6"/>
      <Unknown index="88" dependencies="2 3 4 5 6"/>
      <Unknown index="89" dependencies="3 4 5 6"/>
      <Unknown index="90" dependencies="4 5 6"/>
      <Unknown index="91" dependencies="5 6"/>
      <Unknown index="92" dependencies="6"/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies="2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="95" dependencies="2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="96" dependencies="2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="97" dependencies="2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="98" dependencies="2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="99" dependencies="2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="58" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="59" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="60" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="61" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="62" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="63" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="64" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="65" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="66" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="67" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="68" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="69" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="70" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="71" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="72" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="73" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="74" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="75" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="76" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="77" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="78" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="79" dependencies="5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="80" dependencies="5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="81" dependencies="5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="82" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="83" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="84" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="85" dependencies="5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="86" dependencies="6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="87" dependencies="6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="88" dependencies="2 3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="89" dependencies="3 4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="90" dependencies="4 5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="91" dependencies="5 6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="92" dependencies="6 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="93" dependencies="22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="94" dependencies="2 3 4 5 6 7 8 9 10 11 12 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="95" dependencies="2 3 4 5 6 7 8 9 10 11 12 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="96" dependencies="2 3 4 5 6 7 8 9 10 11 12 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="97" dependencies="2 3 4 5 6 7 8 9 10 11 12 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="98" dependencies="2 3 4 5 6 7 8 9 10 11 12 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="99" dependencies="2 3 4 5 6 7 8 9 10 11 22 23 24 25 45 46 47 48 49 50 51"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 19 20 21 22 23 24 25"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
