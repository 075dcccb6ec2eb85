<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="pd_attitude"
  guid="{3b8e5f0a-7c41-4d2e-9a6b-1f0c2d4e8a57}"
  description="Proportional-derivative attitude stabilizer of a helicopter: cyclic commands from roll and pitch errors and rates, clamped to +-limit; stateless, direct feedthrough"
  author="X-Cell testbed"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="hand-written C (tests/c/fmu/pd_attitude.c)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="pd_attitude"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/rad">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Mode changes (instantiation, initialization, termination, reset)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error; logged whatever is enabled"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.02"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="phi" valueReference="0" causality="input" variability="continuous"
                    description="Roll angle">
      <Real quantity="Angle" unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="theta" valueReference="1" causality="input" variability="continuous"
                    description="Pitch angle">
      <Real quantity="Angle" unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="p" valueReference="2" causality="input" variability="continuous"
                    description="Roll rate (body x)">
      <Real quantity="AngularVelocity" unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="q" valueReference="3" causality="input" variability="continuous"
                    description="Pitch rate (body y)">
      <Real quantity="AngularVelocity" unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="phi_ref" valueReference="4" causality="input" variability="continuous"
                    description="Commanded roll angle">
      <Real quantity="Angle" unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="theta_ref" valueReference="5" causality="input" variability="continuous"
                    description="Commanded pitch angle">
      <Real quantity="Angle" unit="rad" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="delta_lat" valueReference="6" causality="output" variability="continuous"
                    initial="calculated"
                    description="Lateral cyclic: clamp(kp_lat*(phi_ref - phi) - kd_lat*p, -limit, limit)">
      <Real quantity="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="delta_lon" valueReference="7" causality="output" variability="continuous"
                    initial="calculated"
                    description="Longitudinal cyclic: clamp(kp_lon*(theta_ref - theta) - kd_lon*q, -limit, limit)">
      <Real quantity="Angle" unit="rad"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="kp_lat" valueReference="8" causality="parameter" variability="fixed"
                    initial="exact" description="Roll proportional gain">
      <Real unit="rad/rad" start="0.02"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="kd_lat" valueReference="9" causality="parameter" variability="fixed"
                    initial="exact" description="Roll rate (derivative) gain">
      <Real unit="s" start="0.008"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="kp_lon" valueReference="10" causality="parameter" variability="fixed"
                    initial="exact" description="Pitch proportional gain">
      <Real unit="rad/rad" start="0.02"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="kd_lon" valueReference="11" causality="parameter" variability="fixed"
                    initial="exact" description="Pitch rate (derivative) gain">
      <Real unit="s" start="0.008"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="limit" valueReference="12" causality="parameter" variability="fixed"
                    initial="exact" description="Saturation of both cyclic commands">
      <Real quantity="Angle" unit="rad" min="0" start="0.05"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="1 3 5"/>
      <Unknown index="8" dependencies="2 4 6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="1 3 5 9 10 13"/>
      <Unknown index="8" dependencies="2 4 6 11 12 13"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
