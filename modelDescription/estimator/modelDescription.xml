<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="estimator"
  guid="{4f9e2c61-8a3b-4d17-b5e0-2c7a9d1e6f38}"
  description="Online RBF identification of the X-Cell .60 on a moving window and its stability and control derivatives by the Delta and Modified Delta methods (Kantue 2011 ch. 4, appendix C)"
  author="X-Cell testbed"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="fmi2-export (cargo xtask package)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="estimator"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/(m.s)">
      <BaseUnit m="-1" s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
    <Category name="logTraining"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.02"/>

  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" description="body velocity u (sensed)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="2" description="body velocity v (sensed)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="3" description="body velocity w (sensed)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="4" description="roll rate p (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="5" description="pitch rate q (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="6" description="yaw rate r (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="7" description="roll angle phi (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="8" description="pitch angle theta (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a1" valueReference="9" description="longitudinal flapping a1 (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b1" valueReference="10" description="lateral flapping b1 (sensed)" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_lon" valueReference="11" description="longitudinal cyclic perturbation as commanded" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_lat" valueReference="12" description="lateral cyclic perturbation as commanded" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_col" valueReference="13" description="collective perturbation as commanded" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_ped" valueReference="14" description="pedal perturbation as commanded" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_thr" valueReference="15" description="throttle perturbation as commanded" causality="input" variability="continuous">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ax" valueReference="16" description="body acceleration u' (sensed)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ay" valueReference="17" description="body acceleration v' (sensed)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="az" valueReference="18" description="body acceleration w' (sensed)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_dot" valueReference="19" description="roll acceleration (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot" valueReference="20" description="pitch acceleration (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="r_dot" valueReference="21" description="yaw acceleration (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="a1_dot" valueReference="22" description="longitudinal flapping rate (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="b1_dot" valueReference="23" description="lateral flapping rate (sensed)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="100" description="0 thesis (appendix C), 1 scaled, 2 linear, 3 filtered, 4 adaptive, 5 variable window, 6 equation-error least squares (the flight-test peer)" causality="parameter" variability="fixed">
      <Integer min="0" max="6" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="method" valueReference="101" description="0 Delta Method (central differences of a network of absolute values; of sample differences in mode 0, as appendix C trains both methods), 1 Modified Delta Method (a network of sample differences, one input at a time)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="window" valueReference="102" description="moving window length in samples (thesis: 50, 100, 150)" causality="parameter" variability="fixed">
      <Integer min="10" max="500" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="max_neurons" valueReference="103" description="neuron limit of each network (newrb: the number of samples)" causality="parameter" variability="fixed">
      <Integer min="1" max="500" start="150"/>
    </ScalarVariable>
    <ScalarVariable name="spread" valueReference="104" description="newrb spread: a neuron gives 0.5 at this distance (input units; standard deviations in the modes that scale)" causality="parameter" variability="fixed">
      <Real unit="1" min="1e-3" max="1e3" start="0.8326"/>
    </ScalarVariable>
    <ScalarVariable name="goal" valueReference="105" description="training MSE goal of every channel but r_dot (appendix C: 1e-7)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="1e-7"/>
    </ScalarVariable>
    <ScalarVariable name="goal_r_dot" valueReference="106" description="training MSE goal of r_dot (appendix C: 1e-5)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="validation_mse" valueReference="107" description="a stored network is kept while its MSE on the new window is at most this" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="excitation_gate" valueReference="108" description="modes past the thesis: an estimate is updated only while its input's spread is at least this fraction of the largest seen" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="prefilter_hz" valueReference="109" description="modes filtered, adaptive and variable: cut-off of the low-pass on every signal" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.01" max="1e3" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_model" valueReference="110" description="modes past the thesis: model the heading-lock gyro between pedal and tail servo" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="noise_correction" valueReference="111" description="modes past the thesis: correct A_lon and B_lat for the bias the flapping angles' sensor noise puts into them (errors in variables: in closed loop it makes them undershoot), the noise measured online on the window, the correction taken while the estimate qualifies for .ok and, between, the one of the narrowest window that qualified since the network was trained; their .ci95 then grows by half the correction. Off by default: flown as the default with the controller at an interval_shift of 0.25 it met the closed-loop interval goal but lost Monte Carlo fault flights (README)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="enable.ax" valueReference="120" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.ay" valueReference="121" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.az" valueReference="122" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.p_dot" valueReference="123" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.q_dot" valueReference="124" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.r_dot" valueReference="125" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.a1_dot" valueReference="126" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable.b1_dot" valueReference="127" description="whether this channel is identified" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="X_u" valueReference="200" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_theta" valueReference="201" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="X_a1" valueReference="202" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_v" valueReference="203" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="Y_phi" valueReference="204" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_b1" valueReference="205" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Z_w" valueReference="206" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="Z_col" valueReference="207" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="L_v" valueReference="208" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="L_b1" valueReference="209" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_a1" valueReference="210" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_col" valueReference="211" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_r" valueReference="212" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="N_ped" valueReference="213" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_thr" valueReference="214" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="A_a1" valueReference="215" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon" valueReference="216" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="B_b1" valueReference="217" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat" valueReference="218" description="estimated derivative (SI; held between updates; 0 before the first): trust it only while .ok" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_u.ci95" valueReference="300" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_theta.ci95" valueReference="301" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="X_a1.ci95" valueReference="302" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_v.ci95" valueReference="303" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="Y_phi.ci95" valueReference="304" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_b1.ci95" valueReference="305" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Z_w.ci95" valueReference="306" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="Z_col.ci95" valueReference="307" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="L_v.ci95" valueReference="308" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="L_b1.ci95" valueReference="309" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_a1.ci95" valueReference="310" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_col.ci95" valueReference="311" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_r.ci95" valueReference="312" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="N_ped.ci95" valueReference="313" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_thr.ci95" valueReference="314" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="A_a1.ci95" valueReference="315" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon.ci95" valueReference="316" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="B_b1.ci95" valueReference="317" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat.ci95" valueReference="318" description="half-width of a 95% interval on the true derivative, on the present window: .ci95_fit plus, in modes 1 to 5, the bias the flapping angles' sensor noise puts into the estimate (errors in variables: the window fit's first-order bias, the noise measured online from the raw samples' fifth differences; in noisy closed loop it makes the control derivatives undershoot); infinite when the window cannot identify it. Measured in closed loop (every closed-loop-eval case with and without the injected excitation, calm and noisy) it held the derivative in effect on at least 92.5% of the .ok steps of each judged derivative in every kind of flight (A_lon 92.7% and B_lat 92.5% in noisy air without the excitation; 84% and 90% without the allowance), and on every .ok step of the open-loop trust flights. It can be wider than the quarter of the value .ok allows: .ok is judged on .ci95_fit. With noise_correction on, A_lon's and B_lat's values are corrected instead and their interval grows by half the correction" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_u.ci95_fit" valueReference="600" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_theta.ci95_fit" valueReference="601" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="X_a1.ci95_fit" valueReference="602" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_v.ci95_fit" valueReference="603" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="Y_phi.ci95_fit" valueReference="604" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_b1.ci95_fit" valueReference="605" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="Z_w.ci95_fit" valueReference="606" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="Z_col.ci95_fit" valueReference="607" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="L_v.ci95_fit" valueReference="608" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="L_b1.ci95_fit" valueReference="609" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_a1.ci95_fit" valueReference="610" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_col.ci95_fit" valueReference="611" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_r.ci95_fit" valueReference="612" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="N_ped.ci95_fit" valueReference="613" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_thr.ci95_fit" valueReference="614" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="A_a1.ci95_fit" valueReference="615" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon.ci95_fit" valueReference="616" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="B_b1.ci95_fit" valueReference="617" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat.ci95_fit" valueReference="618" description="half-width of the window fit's own 95% interval: the equation-error least-squares standard error corrected for coloured residuals (Morelli and Klein 1997; the correction measured for one channel per step in turn, so at most 8 steps old, and rescaled to the present window's white-residual variance every step) times Student's t at its effective degrees of freedom, plus the estimate's distance from that fit, plus 3% of the estimate for model structure; infinite when the window cannot identify it. It leaves out the errors-in-variables allowance .ci95 adds (in noisy closed loop without excitation it held the true A_lon on only 84% of the .ok steps); it is what .ok is judged on and what nnrfc.fmu's gate moves an accepted estimate by (closed_loop.ssp wires it)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_u.ok" valueReference="400" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="X_theta.ok" valueReference="401" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="X_a1.ok" valueReference="402" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="Y_v.ok" valueReference="403" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="Y_phi.ok" valueReference="404" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="Y_b1.ok" valueReference="405" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="Z_w.ok" valueReference="406" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="Z_col.ok" valueReference="407" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="L_v.ok" valueReference="408" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="L_b1.ok" valueReference="409" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="M_a1.ok" valueReference="410" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="M_col.ok" valueReference="411" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="N_r.ok" valueReference="412" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="N_ped.ok" valueReference="413" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="N_thr.ok" valueReference="414" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="A_a1.ok" valueReference="415" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="A_lon.ok" valueReference="416" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="B_b1.ok" valueReference="417" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="B_lat.ok" valueReference="418" description="the estimate can be trusted now: for the last 0.5 s the window held informative data for it (its input moved: spread at least a tenth of a typical manoeuvre's; its regressor's variance inflation at most 100; it explains at least 5% of its channel), its interval before the errors-in-variables allowance (.ci95_fit) was at most 25% of the value, and the newest sample was usable; a derivative whose input has not moved is never ok" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="net_size.ax" valueReference="500" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.ay" valueReference="501" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.az" valueReference="502" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.p_dot" valueReference="503" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.q_dot" valueReference="504" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.r_dot" valueReference="505" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.a1_dot" valueReference="506" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="net_size.b1_dot" valueReference="507" description="neurons of this channel's network (0 without one)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="memory_bytes" valueReference="510" description="memory the estimator holds: window, networks, training buffers (bytes)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="retrains" valueReference="511" description="network trainings so far, all channels" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="samples" valueReference="512" description="samples in the window" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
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
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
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
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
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
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
