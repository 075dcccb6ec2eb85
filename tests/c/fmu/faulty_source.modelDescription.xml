<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="faulty_source"
  guid="{9d4c2b7e-3f1a-4e85-b6d0-5a8c1e2f7b93}"
  description="A failing sensor: y = value until time reaches t_fail, then NaN (and failed = true); stateless apart from time"
  author="X-Cell testbed"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="hand-written C (tests/c/fmu/faulty_source.c)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="faulty_source"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Mode changes (instantiation, initialization, termination, reset) and the moment the sensor fails"/>
    <Category name="logStatusError" description="Calls that return fmi2Error; logged whatever is enabled"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.02"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="y" valueReference="0" causality="output" variability="continuous"
                    initial="calculated"
                    description="The sensed value: value while time &lt; t_fail, NaN from t_fail on">
      <Real/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="value" valueReference="1" causality="parameter" variability="fixed"
                    initial="exact" description="What the sensor delivers while it works">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="t_fail" valueReference="2" causality="parameter" variability="fixed"
                    initial="exact" description="Time from which y is NaN (to within 1e-9 max(1, |t_fail|))">
      <Real quantity="Time" unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="failed" valueReference="3" causality="output" variability="discrete"
                    initial="calculated" description="Whether the sensor has failed (time &gt;= t_fail)">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="2 3"/>
      <Unknown index="4" dependencies="3"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
