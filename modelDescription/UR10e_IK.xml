<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UR10e_IK" guid="{9f4301b8-eac3-8475-ac2f-fa5156dec97e}" description="UR10e analytic inverse kinematics: all eight branches verified by forward kinematics, the solution nearest the previous one, joint rates" version="0.1.0" generationTool="ur10e_fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="UR10e_IK" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="UR10e_IK" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
    <ScalarVariable name="x" valueReference="0" description="Target TCP position x in the base frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.6914"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="1" description="Target TCP position y in the base frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.17415"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="2" description="Target TCP position z in the base frame" causality="input" variability="continuous">
      <Real unit="m" start="0.67685"/>
    </ScalarVariable>
    <ScalarVariable name="quat.w" valueReference="3" description="Target TCP orientation quaternion, scalar part (normalised inside)" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="quat.x" valueReference="4" description="Target TCP orientation quaternion, x" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="quat.y" valueReference="5" description="Target TCP orientation quaternion, y" causality="input" variability="continuous">
      <Real unit="1" start="0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="quat.z" valueReference="6" description="Target TCP orientation quaternion, z" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="7" description="Target TCP twist [v; w] in the base frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="8" description="Target TCP twist [v; w] in the base frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="9" description="Target TCP twist [v; w] in the base frame" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v[4]" valueReference="10" description="Target TCP twist [v; w] in the base frame" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v[5]" valueReference="11" description="Target TCP twist [v; w] in the base frame" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v[6]" valueReference="12" description="Target TCP twist [v; w] in the base frame" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="13" description="Target TCP acceleration, the time derivative of v" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="14" description="Target TCP acceleration, the time derivative of v" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="15" description="Target TCP acceleration, the time derivative of v" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="16" description="Target TCP acceleration, the time derivative of v" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="17" description="Target TCP acceleration, the time derivative of v" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a[6]" valueReference="18" description="Target TCP acceleration, the time derivative of v" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.x" valueReference="19" description="Tool offset position x in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.y" valueReference="20" description="Tool offset position y in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.z" valueReference="21" description="Tool offset position z in the flange frame" causality="parameter" variability="tunable">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.rx" valueReference="22" description="Tool offset rotation vector component x in the flange frame" causality="parameter" variability="tunable">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.ry" valueReference="23" description="Tool offset rotation vector component y in the flange frame" causality="parameter" variability="tunable">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tcp.rz" valueReference="24" description="Tool offset rotation vector component z in the flange frame" causality="parameter" variability="tunable">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_init[1]" valueReference="25" description="First reference for the nearest solution" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_init[2]" valueReference="26" description="First reference for the nearest solution" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_init[3]" valueReference="27" description="First reference for the nearest solution" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_init[4]" valueReference="28" description="First reference for the nearest solution" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_init[5]" valueReference="29" description="First reference for the nearest solution" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q_init[6]" valueReference="30" description="First reference for the nearest solution" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="branch" valueReference="31" description="0 = the solution nearest the previous output; 1..8 = that branch (1 + 4 shoulder + 2 wrist + elbow)" causality="parameter" variability="tunable">
      <Integer min="0" max="8" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="32" description="Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="33" description="Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="34" description="Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="35" description="Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="36" description="Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="37" description="Chosen solution, each angle shifted by multiples of 2 pi to lie nearest the previous output, within [-2 pi, 2 pi]" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="38" description="Joint velocities J(q)^-1 v (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="39" description="Joint velocities J(q)^-1 v (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="40" description="Joint velocities J(q)^-1 v (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="41" description="Joint velocities J(q)^-1 v (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="42" description="Joint velocities J(q)^-1 v (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="43" description="Joint velocities J(q)^-1 v (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="44" description="Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="45" description="Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="46" description="Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="47" description="Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="48" description="Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="49" description="Joint accelerations J(q)^-1 (a - Jdot qd) (damped least squares where |det J| &lt; 1e-9)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="reachable" valueReference="50" description="False when the requested solution does not exist; q then keeps the last valid solution and qd, qdd are 0" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="solutions" valueReference="51" description="Number of branches holding a solution (0..8)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="valid[1]" valueReference="52" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[2]" valueReference="53" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[3]" valueReference="54" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[4]" valueReference="55" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[5]" valueReference="56" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[6]" valueReference="57" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[7]" valueReference="58" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="valid[8]" valueReference="59" description="valid[b]: branch b holds a solution" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="q_all[1,1]" valueReference="60" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[1,2]" valueReference="61" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[1,3]" valueReference="62" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[1,4]" valueReference="63" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[1,5]" valueReference="64" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[1,6]" valueReference="65" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[2,1]" valueReference="66" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[2,2]" valueReference="67" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[2,3]" valueReference="68" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[2,4]" valueReference="69" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[2,5]" valueReference="70" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[2,6]" valueReference="71" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[3,1]" valueReference="72" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[3,2]" valueReference="73" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[3,3]" valueReference="74" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[3,4]" valueReference="75" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[3,5]" valueReference="76" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[3,6]" valueReference="77" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[4,1]" valueReference="78" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[4,2]" valueReference="79" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[4,3]" valueReference="80" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[4,4]" valueReference="81" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[4,5]" valueReference="82" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[4,6]" valueReference="83" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[5,1]" valueReference="84" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[5,2]" valueReference="85" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[5,3]" valueReference="86" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[5,4]" valueReference="87" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[5,5]" valueReference="88" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[5,6]" valueReference="89" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[6,1]" valueReference="90" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[6,2]" valueReference="91" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[6,3]" valueReference="92" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[6,4]" valueReference="93" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[6,5]" valueReference="94" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[6,6]" valueReference="95" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[7,1]" valueReference="96" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[7,2]" valueReference="97" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[7,3]" valueReference="98" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[7,4]" valueReference="99" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[7,5]" valueReference="100" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[7,6]" valueReference="101" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[8,1]" valueReference="102" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[8,2]" valueReference="103" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[8,3]" valueReference="104" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[8,4]" valueReference="105" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[8,5]" valueReference="106" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_all[8,6]" valueReference="107" description="Row b: branch b&apos;s solution, angles in (-pi, pi]; zeros where valid[b] is false" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="position_error" valueReference="108" description="TCP position residual of the chosen q against the target" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="orientation_error" valueReference="109" description="TCP orientation residual (rotation angle) of the chosen q against the target" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies="1 2 4 5 6 7"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="37" dependencies="1 2 4 5 6 7"/>
      <Unknown index="38" dependencies="1 2 4 5 6 7"/>
      <Unknown index="39" dependencies="1 2 4 5 6 7 8 9 11 12 13"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="43" dependencies="1 2 4 5 6 7 8 9 11 12 13"/>
      <Unknown index="44" dependencies="1 2 4 5 6 7 8 9 11 12 13"/>
      <Unknown index="45" dependencies="1 2 4 5 6 7 8 9 11 12 13 14 15 17 18 19"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
      <Unknown index="49" dependencies="1 2 4 5 6 7 8 9 11 12 13 14 15 17 18 19"/>
      <Unknown index="50" dependencies="1 2 4 5 6 7 8 9 11 12 13 14 15 17 18 19"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="61" dependencies="1 2 4 5 6 7"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="65" dependencies="1 2 4 5 6 7"/>
      <Unknown index="66" dependencies="1 2 4 5 6 7"/>
      <Unknown index="67" dependencies="1 2 4 5 6 7"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="71" dependencies="1 2 4 5 6 7"/>
      <Unknown index="72" dependencies="1 2 4 5 6 7"/>
      <Unknown index="73" dependencies="1 2 4 5 6 7"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="77" dependencies="1 2 4 5 6 7"/>
      <Unknown index="78" dependencies="1 2 4 5 6 7"/>
      <Unknown index="79" dependencies="1 2 4 5 6 7"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="83" dependencies="1 2 4 5 6 7"/>
      <Unknown index="84" dependencies="1 2 4 5 6 7"/>
      <Unknown index="85" dependencies="1 2 4 5 6 7"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="89" dependencies="1 2 4 5 6 7"/>
      <Unknown index="90" dependencies="1 2 4 5 6 7"/>
      <Unknown index="91" dependencies="1 2 4 5 6 7"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="95" dependencies="1 2 4 5 6 7"/>
      <Unknown index="96" dependencies="1 2 4 5 6 7"/>
      <Unknown index="97" dependencies="1 2 4 5 6 7"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="101" dependencies="1 2 4 5 6 7"/>
      <Unknown index="102" dependencies="1 2 4 5 6 7"/>
      <Unknown index="103" dependencies="1 2 4 5 6 7"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="107" dependencies="1 2 4 5 6 7"/>
      <Unknown index="108" dependencies="1 2 4 5 6 7"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="37" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="38" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="39" dependencies="1 2 4 5 6 7 8 9 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="43" dependencies="1 2 4 5 6 7 8 9 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="44" dependencies="1 2 4 5 6 7 8 9 11 12 13 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="45" dependencies="1 2 4 5 6 7 8 9 11 12 13 14 15 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="49" dependencies="1 2 4 5 6 7 8 9 11 12 13 14 15 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="50" dependencies="1 2 4 5 6 7 8 9 11 12 13 14 15 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25"/>
      <Unknown index="61" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="65" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="66" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="67" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="71" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="72" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="73" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="77" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="78" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="79" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="83" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="84" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="85" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="89" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="90" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="91" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="95" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="96" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="97" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="101" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="102" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="103" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="107" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="108" dependencies="1 2 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
