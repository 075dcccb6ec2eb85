<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="nnrfc"
  guid="{b3d5e7a2-6c41-4f08-9e2d-7a1c5b3f8e60}"
  description="Neural-network reconfigurable attitude controller of the X-Cell .60: dynamic inversion through the flapping states with an RBF adaptive element and pseudo-control hedging (Kantue 2011 ch. 5)"
  author="X-Cell testbed"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="fmi2-export (cargo xtask package)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="nnrfc"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
    <Category name="logController"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.02"/>

  <ModelVariables>
    <ScalarVariable name="phi" valueReference="1" description="roll angle (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="2" description="pitch angle (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="3" description="roll rate (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="4" description="pitch rate (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a1" valueReference="5" description="longitudinal flapping (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b1" valueReference="6" description="lateral flapping (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_dot" valueReference="7" description="roll acceleration (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot" valueReference="8" description="pitch acceleration (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref" valueReference="9" description="roll attitude command about trim.phi (0 holds the trim)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="10" description="pitch attitude command about trim.theta (0 holds the trim)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.lon" valueReference="11" description="added to delta_lon after the law and its limit (test input)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.lat" valueReference="12" description="added to delta_lat after the law and its limit (test input)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="L_b1" valueReference="20" description="estimate from estimator.fmu" causality="input" variability="discrete">
      <Real unit="1/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="M_a1" valueReference="21" description="estimate from estimator.fmu" causality="input" variability="discrete">
      <Real unit="1/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="A_a1" valueReference="22" description="estimate from estimator.fmu" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="B_b1" valueReference="23" description="estimate from estimator.fmu" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon" valueReference="24" description="estimate from estimator.fmu" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat" valueReference="25" description="estimate from estimator.fmu" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="L_b1.ok" valueReference="30" description="whether the estimate is valid (estimator.fmu's .ok)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="M_a1.ok" valueReference="31" description="whether the estimate is valid (estimator.fmu's .ok)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="A_a1.ok" valueReference="32" description="whether the estimate is valid (estimator.fmu's .ok)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="B_b1.ok" valueReference="33" description="whether the estimate is valid (estimator.fmu's .ok)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon.ok" valueReference="34" description="whether the estimate is valid (estimator.fmu's .ok)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat.ok" valueReference="35" description="whether the estimate is valid (estimator.fmu's .ok)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="L_b1.ci95_fit" valueReference="40" description="half-width of the estimator's fit interval (estimator.fmu's .ci95_fit: its 95% interval before the errors-in-variables allowance; 0 when not connected): an accepted estimate is moved interval_shift of these toward the larger magnitude; with bound_shift (off by default) one that is not .ok keeps the value in use within bound_shift of these of it" causality="input" variability="discrete">
      <Real unit="1/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="M_a1.ci95_fit" valueReference="41" description="half-width of the estimator's fit interval (estimator.fmu's .ci95_fit: its 95% interval before the errors-in-variables allowance; 0 when not connected): an accepted estimate is moved interval_shift of these toward the larger magnitude; with bound_shift (off by default) one that is not .ok keeps the value in use within bound_shift of these of it" causality="input" variability="discrete">
      <Real unit="1/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="A_a1.ci95_fit" valueReference="42" description="half-width of the estimator's fit interval (estimator.fmu's .ci95_fit; 0 when not connected): a .ok estimate of this flapping term is used only if the a priori value lies more than rotor_significance of these from it" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="B_b1.ci95_fit" valueReference="43" description="half-width of the estimator's fit interval (estimator.fmu's .ci95_fit; 0 when not connected): a .ok estimate of this flapping term is used only if the a priori value lies more than rotor_significance of these from it" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon.ci95_fit" valueReference="44" description="half-width of the estimator's fit interval (estimator.fmu's .ci95_fit: its 95% interval before the errors-in-variables allowance; 0 when not connected): an accepted estimate is moved interval_shift of these toward the larger magnitude; with bound_shift (off by default) one that is not .ok keeps the value in use within bound_shift of these of it" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat.ci95_fit" valueReference="45" description="half-width of the estimator's fit interval (estimator.fmu's .ci95_fit: its 95% interval before the errors-in-variables allowance; 0 when not connected): an accepted estimate is moved interval_shift of these toward the larger magnitude; with bound_shift (off by default) one that is not .ok keeps the value in use within bound_shift of these of it" causality="input" variability="discrete">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trim_speed" valueReference="100" description="forward speed of the flight condition the a priori model is trimmed at" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0" max="25" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="use_estimates" valueReference="101" description="use the estimator's derivatives while valid (false: a priori only)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="adaptation" valueReference="102" description="run the neural-network adaptive element (false: plain dynamic inversion)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="roll.pole" valueReference="103" description="roll error dynamics: real pole" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.01" max="200" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="roll.zeta" valueReference="104" description="roll error dynamics: damping of the complex pair" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="5" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="roll.omega_ratio" valueReference="105" description="roll error dynamics: frequency of the complex pair over sqrt(L_b1)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="200" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.pole" valueReference="106" description="pitch error dynamics: real pole" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.01" max="200" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.zeta" valueReference="107" description="pitch error dynamics: damping of the complex pair" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="5" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.omega_ratio" valueReference="108" description="pitch error dynamics: frequency of the complex pair over sqrt(M_a1)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="200" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="reference.pole" valueReference="109" description="attitude command filter: real pole" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.01" max="200" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="reference.zeta" valueReference="110" description="attitude command filter: damping of the complex pair" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="5" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="reference.omega" valueReference="111" description="attitude command filter: frequency of the complex pair" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.01" max="200" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="cyclic_limit" valueReference="112" description="cyclic authority the controller uses, each way (hedged beyond)" causality="parameter" variability="fixed">
      <Real unit="rad" min="1e-3" max="0.3" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="e_modification" valueReference="113" description="e-modification gain of the weight update" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1e3" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_bound" valueReference="114" description="projection bound on each output's weight norm" causality="parameter" variability="fixed">
      <Real unit="rad/s3" min="0" max="1e9" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="estimate_tau" valueReference="115" description="time constant with which the model moves to an accepted estimate" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="estimate_ratio" valueReference="116" description="an estimate is accepted only up to this factor above its a priori value, same sign (the inversion divides by it: a high estimate lowers the loop gain)" causality="parameter" variability="fixed">
      <Real unit="1" min="1" max="100" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="measured_acceleration" valueReference="117" description="track the sensed p_dot, q_dot (false: the model's L_b1 b1, M_a1 a1, as the thesis's model)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_ratio" valueReference="118" description="the flapping terms A_a1, B_b1 (rotor properties) are accepted only within this factor of a priori" causality="parameter" variability="fixed">
      <Real unit="1" min="1" max="100" start="1.3"/>
    </ScalarVariable>
    <ScalarVariable name="roll.rate_error_weight" valueReference="119" description="roll: weight of the rate and acceleration errors in the adaptive element's training signal (Q = diag(k0^2, (w k1)^2, (w k2)^2))" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.rate_error_weight" valueReference="120" description="pitch: weight of the rate and acceleration errors in the adaptive element's training signal" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="roll.learning_rate" valueReference="121" description="roll adaptive output's learning rate: a constant inversion error is learnt at half this rate (1/s)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1e6" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="pitch.learning_rate" valueReference="122" description="pitch adaptive output's learning rate: a constant inversion error is learnt at half this rate (1/s)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1e6" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="adaptive_bandwidth" valueReference="123" description="bandwidth of the first-order low-pass between the adaptive element and the pseudo-control (0: none)" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" max="1e3" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="gain_rise_rate" valueReference="124" description="the fastest the loop gain may rise through a derivative in use falling in magnitude (logarithmic rate: ln 2 = doubling in one second; 0: no limit)" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="estimate_floor" valueReference="125" description="an estimate is accepted only down to this fraction of its a priori value (the inversion divides by it: a low estimate raises the loop gain)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="1" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="interval_shift" valueReference="126" description="an accepted estimate of L_b1, M_a1, A_lon or B_lat is moved by this many of its ci95_fit half-widths (the estimator's fit interval, before the errors-in-variables allowance of its .ci95) toward the larger magnitude, the side where the loop gain falls (0.5: about one standard error; 1: the end of its 95% interval; 0: the estimate itself)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="bound_shift" valueReference="127" description="an estimate of L_b1, M_a1, A_lon or B_lat that is not .ok, of the a priori sign, with a ci95_fit reported (&gt; 0) and at most bound_width of its value, keeps the value in use within the estimate plus or minus this many ci95_fit half-widths: a value in use outside moves to the nearer edge if that edge is within the acceptance range (estimate_floor to estimate_ratio of a priori) (0, the default: estimates that are not .ok are ignored; 1: its 95% interval; off because the fit interval leaves out the errors-in-variables bias and from states trained in turbulence the 100 ms delay margin was lost, README)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bound_width" valueReference="128" description="an estimate that is not .ok bounds the value in use (bound_shift) only if its ci95_fit half-width is at most this fraction of its value (0.5: twice the quarter estimator.fmu's .ok allows)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_significance" valueReference="129" description="a .ok estimate of A_a1 or B_b1 within rotor_ratio is used only if it lies more than this many of its ci95_fit half-widths from the a priori value, else the a priori value is used (1, the default: its 95% interval must exclude a priori; 0: any estimate within rotor_ratio)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="trim.phi" valueReference="150" description="roll angle at trim of the a priori model" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.theta" valueReference="151" description="pitch angle at trim of the a priori model" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.a1" valueReference="152" description="longitudinal flapping at trim of the a priori model" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.b1" valueReference="153" description="lateral flapping at trim of the a priori model" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="apriori.L_b1" valueReference="160" description="a priori value: the nominal model linearized at trim_speed" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="apriori.M_a1" valueReference="161" description="a priori value: the nominal model linearized at trim_speed" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="apriori.A_a1" valueReference="162" description="a priori value: the nominal model linearized at trim_speed" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="apriori.B_b1" valueReference="163" description="a priori value: the nominal model linearized at trim_speed" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="apriori.A_lon" valueReference="164" description="a priori value: the nominal model linearized at trim_speed" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="apriori.B_lat" valueReference="165" description="a priori value: the nominal model linearized at trim_speed" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_lon" valueReference="200" description="longitudinal cyclic perturbation about trim" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_lat" valueReference="201" description="lateral cyclic perturbation about trim" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="nu_ad.roll" valueReference="202" description="adaptive element's correction of the roll pseudo-control" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="nu_ad.pitch" valueReference="203" description="adaptive element's correction of the pitch pseudo-control" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="hedge.roll" valueReference="204" description="roll pseudo-control lost to the cyclic limit" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="hedge.pitch" valueReference="205" description="pitch pseudo-control lost to the cyclic limit" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="phi_rm" valueReference="206" description="reference model roll attitude (absolute: trim.phi plus the filtered command)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_rm" valueReference="207" description="reference model pitch attitude (absolute: trim.theta plus the filtered command)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="weights.roll" valueReference="208" description="norm of the roll output's network weights" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="weights.pitch" valueReference="209" description="norm of the pitch output's network weights" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="saturated.roll" valueReference="210" description="lateral cyclic at its limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="saturated.pitch" valueReference="211" description="longitudinal cyclic at its limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="held_steps" valueReference="212" description="steps with NaN or infinite measurements (outputs held)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="nu_ad_network.roll" valueReference="213" description="the adaptive network's own roll output before the adaptive_bandwidth low-pass (equal to nu_ad.roll without it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="nu_ad_network.pitch" valueReference="214" description="the adaptive network's own pitch output before the adaptive_bandwidth low-pass" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s3"/>
    </ScalarVariable>
    <ScalarVariable name="model.L_b1" valueReference="220" description="the value the inversion uses" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="model.M_a1" valueReference="221" description="the value the inversion uses" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="model.A_a1" valueReference="222" description="the value the inversion uses" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="model.B_b1" valueReference="223" description="the value the inversion uses" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="model.A_lon" valueReference="224" description="the value the inversion uses" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="model.B_lat" valueReference="225" description="the value the inversion uses" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="from_estimate.L_b1" valueReference="230" description="whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="from_estimate.M_a1" valueReference="231" description="whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="from_estimate.A_a1" valueReference="232" description="whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="from_estimate.B_b1" valueReference="233" description="whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="from_estimate.A_lon" valueReference="234" description="whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="from_estimate.B_lat" valueReference="235" description="whether the latest estimate moved the value in use: taken (.ok, plausible) or, not .ok, its interval ruling that value out (bound_shift)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="71" dependencies="1 2 3 4 5 6 8 10 11"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 9 12"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 9"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 8 10"/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 9"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 8 10"/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies="1 2 3 4 5 6"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6"/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
