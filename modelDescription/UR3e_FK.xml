<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UR3e_FK" guid="{5367eff5-c82d-86a0-bc56-bde7828361dd}" description="UR3e forward kinematics: TCP pose, orientation in four forms, geometric Jacobian and TCP twist" version="0.1.0" generationTool="ur10e_fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="UR3e_FK" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="UR3e_FK" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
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
    <ScalarVariable name="qd[1]" valueReference="6" description="Joint velocities (only v depends on them)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="7" description="Joint velocities (only v depends on them)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="8" description="Joint velocities (only v depends on them)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="9" description="Joint velocities (only v depends on them)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="10" description="Joint velocities (only v depends on them)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="11" description="Joint velocities (only v depends on them)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.x" valueReference="12" description="Tool offset position x in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.y" valueReference="13" description="Tool offset position y in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.z" valueReference="14" description="Tool offset position z in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.rx" valueReference="15" description="Tool offset rotation vector component x in the flange frame" causality="parameter" variability="tunable">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.ry" valueReference="16" description="Tool offset rotation vector component y in the flange frame" causality="parameter" variability="tunable">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.rz" valueReference="17" description="Tool offset rotation vector component z in the flange frame" causality="parameter" variability="tunable">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="18" description="TCP position x in the base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="19" description="TCP position y in the base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="20" description="TCP position z in the base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="21" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="22" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="23" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="24" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="25" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="26" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="27" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="28" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="29" description="TCP orientation: rotation matrix from the TCP frame to the base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.w" valueReference="30" description="TCP orientation, canonical unit quaternion, scalar part (&gt;= 0)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.x" valueReference="31" description="TCP orientation, canonical unit quaternion, x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.y" valueReference="32" description="TCP orientation, canonical unit quaternion, y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.z" valueReference="33" description="TCP orientation, canonical unit quaternion, z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="roll" valueReference="34" description="TCP orientation: roll about x, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="35" description="TCP orientation: pitch about y, in [-pi/2, pi/2]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="yaw" valueReference="36" description="TCP orientation: yaw about z" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rx" valueReference="37" description="TCP orientation, rotation vector x (axis times angle, angle in [0, pi])" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ry" valueReference="38" description="TCP orientation, rotation vector y" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="rz" valueReference="39" description="TCP orientation, rotation vector z" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,1]" valueReference="40" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,2]" valueReference="41" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,3]" valueReference="42" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,4]" valueReference="43" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,5]" valueReference="44" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,6]" valueReference="45" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,1]" valueReference="46" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,2]" valueReference="47" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,3]" valueReference="48" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,4]" valueReference="49" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,5]" valueReference="50" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,6]" valueReference="51" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,1]" valueReference="52" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,2]" valueReference="53" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,3]" valueReference="54" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,4]" valueReference="55" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,5]" valueReference="56" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,6]" valueReference="57" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,1]" valueReference="58" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,2]" valueReference="59" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,3]" valueReference="60" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,4]" valueReference="61" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,5]" valueReference="62" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[4,6]" valueReference="63" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,1]" valueReference="64" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,2]" valueReference="65" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,3]" valueReference="66" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,4]" valueReference="67" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,5]" valueReference="68" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[5,6]" valueReference="69" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,1]" valueReference="70" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,2]" valueReference="71" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,3]" valueReference="72" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,4]" valueReference="73" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,5]" valueReference="74" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="J[6,6]" valueReference="75" description="Geometric Jacobian of the TCP: rows 1-3 linear velocity (m per rad), rows 4-6 angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="76" description="TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="77" description="TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="78" description="TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[4]" valueReference="79" description="TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[5]" valueReference="80" description="TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[6]" valueReference="81" description="TCP twist J qd: linear velocity of the TCP point, then angular velocity, base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="detJ" valueReference="82" description="Determinant of J: zero at the elbow, wrist and shoulder singularities" causality="output" variability="continuous">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.elbow" valueReference="83" description="sin(q3): zero with the elbow stretched or folded (workspace boundary)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.wrist" valueReference="84" description="sin(q5): zero when the axes of joints 4 and 6 are parallel (interior wrist singularity)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.shoulder" valueReference="85" description="Signed distance of the wrist centre from the plane of the first two joint axes: zero at the shoulder singularity" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies="1 2 3 4 5 6"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6"/>
      <Unknown index="21" dependencies="2 3 4 5 6"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6"/>
      <Unknown index="28" dependencies="2 3 4 5 6"/>
      <Unknown index="29" dependencies="2 3 4 5 6"/>
      <Unknown index="30" dependencies="2 3 4 5 6"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6"/>
      <Unknown index="35" dependencies="2 3 4 5 6"/>
      <Unknown index="36" dependencies="2 3 4 5 6"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6"/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies="2 3 4 5 6"/>
      <Unknown index="55" dependencies="2 3 4 5 6"/>
      <Unknown index="56" dependencies="2 3 4 5 6"/>
      <Unknown index="57" dependencies="2 3 4 5 6"/>
      <Unknown index="58" dependencies="2 3 4 5 6"/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies="1"/>
      <Unknown index="61" dependencies="1"/>
      <Unknown index="62" dependencies="1"/>
      <Unknown index="63" dependencies="1 2 3 4"/>
      <Unknown index="64" dependencies="1 2 3 4 5"/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies="1"/>
      <Unknown index="67" dependencies="1"/>
      <Unknown index="68" dependencies="1"/>
      <Unknown index="69" dependencies="1 2 3 4"/>
      <Unknown index="70" dependencies="1 2 3 4 5"/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies="2 3 4"/>
      <Unknown index="76" dependencies="2 3 4 5"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="79" dependencies="2 3 4 5 6 8 9 10 11 12"/>
      <Unknown index="80" dependencies="1 2 3 4 5 8 9 10 11 12"/>
      <Unknown index="81" dependencies="1 2 3 4 5 8 9 10 11 12"/>
      <Unknown index="82" dependencies="2 3 4 5 7 11 12"/>
      <Unknown index="83" dependencies="2 3 4 5"/>
      <Unknown index="84" dependencies="3"/>
      <Unknown index="85" dependencies="5"/>
      <Unknown index="86" dependencies="2 3 4"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="21" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="28" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="29" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="30" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="35" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="36" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="53" dependencies="13 14 15 16 17 18"/>
      <Unknown index="54" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="55" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="56" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="57" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="58" dependencies="2 3 4 5 6 13 14 15 16 17 18"/>
      <Unknown index="59" dependencies="13 14 15 16 17 18"/>
      <Unknown index="60" dependencies="1 13 14 15 16 17 18"/>
      <Unknown index="61" dependencies="1 13 14 15 16 17 18"/>
      <Unknown index="62" dependencies="1 13 14 15 16 17 18"/>
      <Unknown index="63" dependencies="1 2 3 4 13 14 15 16 17 18"/>
      <Unknown index="64" dependencies="1 2 3 4 5 13 14 15 16 17 18"/>
      <Unknown index="65" dependencies="13 14 15 16 17 18"/>
      <Unknown index="66" dependencies="1 13 14 15 16 17 18"/>
      <Unknown index="67" dependencies="1 13 14 15 16 17 18"/>
      <Unknown index="68" dependencies="1 13 14 15 16 17 18"/>
      <Unknown index="69" dependencies="1 2 3 4 13 14 15 16 17 18"/>
      <Unknown index="70" dependencies="1 2 3 4 5 13 14 15 16 17 18"/>
      <Unknown index="71" dependencies="13 14 15 16 17 18"/>
      <Unknown index="72" dependencies="13 14 15 16 17 18"/>
      <Unknown index="73" dependencies="13 14 15 16 17 18"/>
      <Unknown index="74" dependencies="13 14 15 16 17 18"/>
      <Unknown index="75" dependencies="2 3 4 13 14 15 16 17 18"/>
      <Unknown index="76" dependencies="2 3 4 5 13 14 15 16 17 18"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="79" dependencies="2 3 4 5 6 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="80" dependencies="1 2 3 4 5 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="81" dependencies="1 2 3 4 5 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="82" dependencies="2 3 4 5 7 11 12 13 14 15 16 17 18"/>
      <Unknown index="83" dependencies="2 3 4 5"/>
      <Unknown index="84" dependencies="3"/>
      <Unknown index="85" dependencies="5"/>
      <Unknown index="86" dependencies="2 3 4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
