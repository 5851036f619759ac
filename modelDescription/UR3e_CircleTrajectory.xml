<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="UR3e_CircleTrajectory" guid="{98b72e51-e99f-8df7-b6e7-e3309ca6150b}" description="Circular TCP reference path with constant orientation (momentum-observer experiment): pose, twist and its derivative" version="0.1.0" generationTool="ur10e_fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="UR3e_CircleTrajectory" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="UR3e_CircleTrajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <ScalarVariable name="center.x" valueReference="0" description="Circle centre x in the base frame" causality="parameter" variability="fixed">
      <Real unit="m" min="-2" max="2" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="center.y" valueReference="1" description="Circle centre y in the base frame" causality="parameter" variability="fixed">
      <Real unit="m" min="-2" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="2" description="Circle radius" causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="2" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="height" valueReference="3" description="Height of the circle&apos;s plane z = height" causality="parameter" variability="fixed">
      <Real unit="m" min="-2" max="2" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="4" description="Time for one revolution at full speed" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="ramp" valueReference="5" description="0 = start at full angular speed; &gt; 0 = smooth speed-up over this time (0 or at least 1e-3 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="orientation.w" valueReference="6" description="Constant TCP orientation quaternion, scalar part (normalised inside)" causality="parameter" variability="fixed">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="orientation.x" valueReference="7" description="Constant TCP orientation quaternion, x" causality="parameter" variability="fixed">
      <Real unit="1" min="-1" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="orientation.y" valueReference="8" description="Constant TCP orientation quaternion, y" causality="parameter" variability="fixed">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="orientation.z" valueReference="9" description="Constant TCP orientation quaternion, z" causality="parameter" variability="fixed">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="TCP position x in the base frame at the current time" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="TCP position y in the base frame at the current time" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="12" description="TCP position z in the base frame at the current time" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="quat.w" valueReference="13" description="TCP orientation, canonical unit quaternion, scalar part (&gt;= 0)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.x" valueReference="14" description="TCP orientation, canonical unit quaternion, x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.y" valueReference="15" description="TCP orientation, canonical unit quaternion, y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="quat.z" valueReference="16" description="TCP orientation, canonical unit quaternion, z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="17" description="TCP twist [v; w] in the base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="18" description="TCP twist [v; w] in the base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="19" description="TCP twist [v; w] in the base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[4]" valueReference="20" description="TCP twist [v; w] in the base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[5]" valueReference="21" description="TCP twist [v; w] in the base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[6]" valueReference="22" description="TCP twist [v; w] in the base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="23" description="Time derivative of the twist" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="24" description="Time derivative of the twist" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="25" description="Time derivative of the twist" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="26" description="Time derivative of the twist" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="27" description="Time derivative of the twist" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a[6]" valueReference="28" description="Time derivative of the twist" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="1 2 3 4 5 6"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6"/>
      <Unknown index="13" dependencies="4"/>
      <Unknown index="14" dependencies="7 8 9 10"/>
      <Unknown index="15" dependencies="7 8 9 10"/>
      <Unknown index="16" dependencies="7 8 9 10"/>
      <Unknown index="17" dependencies="7 8 9 10"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
