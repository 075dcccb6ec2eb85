<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="heli"
  guid="{6c1a0f1e-58b2-4e0c-9d1a-7e3b2a6f0c01}"
  description="MIT X-Cell .60 miniature helicopter: nonlinear 6-DOF plant of Kantue (2011) ch. 2 after Gavrilets, Mettler and Feron (2003), trimmed at initialization"
  author="X-Cell testbed"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="fmi2-export (cargo xtask package)"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="heli"
    completedIntegratorStepNotNeeded="true"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"/>

  <CoSimulation
    modelIdentifier="heli"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"/>

  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="s/rad">
      <BaseUnit s="1" rad="-1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
    <Category name="logTrim"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.02"/>

  <ModelVariables>
    <ScalarVariable name="delta_lon" valueReference="1" description="longitudinal cyclic perturbation about trim; positive tilts the disc back (nose up)" causality="input" variability="continuous">
      <Real unit="rad" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_lat" valueReference="2" description="lateral cyclic perturbation about trim; positive tilts the disc right (roll right)" causality="input" variability="continuous">
      <Real unit="rad" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_col" valueReference="3" description="collective pitch perturbation about trim; positive raises thrust" causality="input" variability="continuous">
      <Real unit="rad" min="-0.3" max="0.3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_ped" valueReference="4" description="pedal as tail rotor pitch perturbation into the heading-lock gyro; positive yaws right" causality="input" variability="continuous">
      <Real unit="rad" min="-0.5" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_thr" valueReference="5" description="throttle perturbation added to the governor's command" causality="input" variability="continuous">
      <Real unit="1" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eff_lon" valueReference="6" description="effectiveness of delta_lon: multiplies the perturbation about trim" causality="input" variability="continuous">
      <Real unit="1" min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="eff_lat" valueReference="7" description="effectiveness of delta_lat: multiplies the perturbation about trim" causality="input" variability="continuous">
      <Real unit="1" min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="eff_col" valueReference="8" description="effectiveness of delta_col: multiplies the perturbation about trim" causality="input" variability="continuous">
      <Real unit="1" min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="eff_ped" valueReference="9" description="effectiveness of the tail rotor pitch perturbation (pedal and gyro)" causality="input" variability="continuous">
      <Real unit="1" min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault_hub_stiffness" valueReference="10" description="multiplier on the hub torsional stiffness K_beta" causality="input" variability="continuous">
      <Real unit="1" min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="fault_engine_power" valueReference="11" description="multiplier on the engine's maximum power P_eng_max" causality="input" variability="continuous">
      <Real unit="1" min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wind_N" valueReference="12" description="steady wind (air velocity over ground), north-east-down, added to the turbulence" causality="input" variability="continuous">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_E" valueReference="13" description="steady wind (air velocity over ground), north-east-down, added to the turbulence" causality="input" variability="continuous">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_D" valueReference="14" description="steady wind (air velocity over ground), north-east-down, added to the turbulence" causality="input" variability="continuous">
      <Real unit="m/s" min="-50" max="50" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_lon" valueReference="15" description="transport delay of delta_lon at the plant (Co-Simulation; a latency fault, and how a time-delay margin is measured): the rotor sees the cyclic commanded this long before, at the integration step's resolution" causality="input" variability="continuous">
      <Real unit="s" min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_lat" valueReference="16" description="transport delay of delta_lat at the plant (Co-Simulation; a latency fault, and how a time-delay margin is measured): the rotor sees the cyclic commanded this long before, at the integration step's resolution" causality="input" variability="continuous">
      <Real unit="s" min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="trim_speed" valueReference="100" description="forward speed of the level trim computed at initialization" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0" max="25" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude" valueReference="101" description="height above ground: start position and turbulence scale lengths" causality="parameter" variability="fixed">
      <Real unit="m" min="3" max="300" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="turbulence_W20" valueReference="102" description="wind speed at 6 m of the Dryden model: 0 calm, 7.6 light, 15.3 moderate, 22.9 severe" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0" max="30" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="turbulence_V_min" valueReference="103" description="least mean speed of the frozen-field turbulence (hover uses it)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.5" max="30" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_noise" valueReference="104" description="sensor noise fraction: y (1 + f n1) + f scale n2 (0.05 in the thesis's noisy case)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="integration_step" valueReference="105" description="largest RK4 step inside a communication step" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-4" max="0.02" start="4e-3"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_Kp" valueReference="106" description="heading-lock gyro: tail pitch per yaw rate" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-3" max="1" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_Ki" valueReference="107" description="heading-lock gyro: tail pitch per heading error" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.velocity" valueReference="108" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0" max="1e3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.attitude" valueReference="109" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="1e3" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.rate" valueReference="110" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" max="1e3" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.flapping" valueReference="111" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="rad" min="0" max="1e3" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.acceleration" valueReference="112" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" max="1e3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.angular_acceleration" valueReference="113" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="rad/s2" min="0" max="1e3" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="noise_scale.flapping_rate" valueReference="114" description="reference magnitude of the additive sensor noise of this signal group" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" max="1e3" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="120" description="seed of turbulence and sensor noise: same seed, same result, bit for bit" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="imu_suspension" valueReference="121" description="rate gyros on the resonant avionics suspension (f_p_s, f_q_s, f_r_s, xi_s); Co-Simulation only" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="gyro_on" valueReference="122" description="heading-lock gyro in the loop; off, delta_ped drives the tail servo directly" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="A_lon_nom" valueReference="200" description="Longitudinal cyclic to flap gain at nominal rotor speed, A_δlon^nom (rad/rad)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="20" start="4.2"/>
    </ScalarVariable>
    <ScalarVariable name="a_mr" valueReference="201" description="Main rotor blade lift curve slope a_mr (1/rad)." causality="parameter" variability="fixed">
      <Real unit="1/rad" min="0.1" max="10" start="5.5"/>
    </ScalarVariable>
    <ScalarVariable name="a_tr" valueReference="202" description="Tail rotor blade lift curve slope a_tr (1/rad)." causality="parameter" variability="fixed">
      <Real unit="1/rad" min="0.1" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="B_lat_nom" valueReference="203" description="Lateral cyclic to flap gain at nominal rotor speed, B_δlat^nom (rad/rad)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="20" start="4.2"/>
    </ScalarVariable>
    <ScalarVariable name="CLa_vf" valueReference="204" description="Vertical fin lift curve slope C_Lα^vf (1/rad)." causality="parameter" variability="fixed">
      <Real unit="1/rad" min="0" max="10" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="CLa_ht" valueReference="205" description="Horizontal stabilizer lift curve slope C_Lα^ht (1/rad)." causality="parameter" variability="fixed">
      <Real unit="1/rad" min="0" max="10" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="CD0_mr" valueReference="206" description="Main rotor blade zero-lift drag coefficient C_D0^mr (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.5" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="CTmax_mr" valueReference="207" description="Main rotor maximum thrust coefficient C_Tmax^mr (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="1e-4" max="0.1" start="0.0055"/>
    </ScalarVariable>
    <ScalarVariable name="c_mr" valueReference="208" description="Main rotor chord c_mr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="1e-3" max="1" start="0.058"/>
    </ScalarVariable>
    <ScalarVariable name="CD0_tr" valueReference="209" description="Tail rotor blade zero-lift drag coefficient C_D0^tr (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.5" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="CTmax_tr" valueReference="210" description="Tail rotor maximum thrust coefficient C_Tmax^tr (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="1e-4" max="0.5" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="c_tr" valueReference="211" description="Tail rotor chord c_tr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="1e-3" max="1" start="0.029"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_trim" valueReference="212" description="Tail rotor pitch trim offset δ_r^trim (rad): the trim solver's first guess." causality="parameter" variability="fixed">
      <Real unit="rad" min="-0.5" max="0.5" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="eps_vf_tr" valueReference="213" description="Fraction of the vertical fin exposed to the tail rotor induced velocity ε_vf^tr (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="f_p_s" valueReference="214" description="Rolling resonance frequency of the avionics suspension f_p^s (Hz)." causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.1" max="1e3" start="12.5"/>
    </ScalarVariable>
    <ScalarVariable name="f_q_s" valueReference="215" description="Pitching resonance frequency of the avionics suspension f_q^s (Hz)." causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.1" max="1e3" start="9"/>
    </ScalarVariable>
    <ScalarVariable name="f_r_s" valueReference="216" description="Yawing resonance frequency of the avionics suspension f_r^s (Hz)." causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.1" max="1e3" start="9.6"/>
    </ScalarVariable>
    <ScalarVariable name="gamma_fb" valueReference="217" description="Stabilizer bar Lock number γ_fb (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="h_mr" valueReference="218" description="Main rotor hub height above the c.g. h_mr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="-1" max="2" start="0.235"/>
    </ScalarVariable>
    <ScalarVariable name="h_tr" valueReference="219" description="Tail rotor hub height above the c.g. h_tr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="1e-3" max="2" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="I_beta_mr" valueReference="220" description="Main rotor blade flapping inertia I_β,mr (kg m²)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-4" max="10" start="0.038"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx" valueReference="221" description="Rolling moment of inertia I_xx (kg m²)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-3" max="100" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy" valueReference="222" description="Pitching moment of inertia I_yy (kg m²)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-3" max="100" start="0.34"/>
    </ScalarVariable>
    <ScalarVariable name="Izz" valueReference="223" description="Yawing moment of inertia I_zz (kg m²)." causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-3" max="100" start="0.28"/>
    </ScalarVariable>
    <ScalarVariable name="K_beta" valueReference="224" description="Hub torsional stiffness K_β (N m/rad)." causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0" max="1e3" start="54"/>
    </ScalarVariable>
    <ScalarVariable name="K_i" valueReference="225" description="Integral governor gain K_i (1/rad)." causality="parameter" variability="fixed">
      <Real unit="1/rad" min="0" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="K_p" valueReference="226" description="Proportional governor gain K_p (s/rad)." causality="parameter" variability="fixed">
      <Real unit="s/rad" min="0" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="K_mu" valueReference="227" description="Scaling of the flap response to speed variation K_μ (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="l_ht" valueReference="228" description="Stabilizer location behind the c.g. l_ht (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="0" max="5" start="0.71"/>
    </ScalarVariable>
    <ScalarVariable name="l_tr" valueReference="229" description="Tail rotor hub location behind the c.g. l_tr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.01" max="5" start="0.91"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="230" description="Helicopter mass m (kg)." causality="parameter" variability="fixed">
      <Real unit="kg" min="0.1" max="200" start="8.2"/>
    </ScalarVariable>
    <ScalarVariable name="n_es" valueReference="231" description="Gear ratio of the engine shaft to the main rotor n_es (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="100" start="9"/>
    </ScalarVariable>
    <ScalarVariable name="n_tr" valueReference="232" description="Gear ratio of the tail rotor to the main rotor n_tr (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="100" start="4.66"/>
    </ScalarVariable>
    <ScalarVariable name="Omega_nom" valueReference="233" description="Nominal main rotor speed Ω_nom (rad/s), also the governor's set point." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="10" max="1e3" start="167"/>
    </ScalarVariable>
    <ScalarVariable name="P_eng_idle" valueReference="234" description="Engine idle power P_eng^idle (W)." causality="parameter" variability="fixed">
      <Real unit="W" min="0" max="1e5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P_eng_max" valueReference="235" description="Engine maximum power P_eng^max (W)." causality="parameter" variability="fixed">
      <Real unit="W" min="1" max="1e5" start="2e3"/>
    </ScalarVariable>
    <ScalarVariable name="R_mr" valueReference="236" description="Main rotor radius R_mr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="10" start="0.775"/>
    </ScalarVariable>
    <ScalarVariable name="R_tr" valueReference="237" description="Tail rotor radius R_tr (m)." causality="parameter" variability="fixed">
      <Real unit="m" min="0.01" max="5" start="0.13"/>
    </ScalarVariable>
    <ScalarVariable name="S_x_fus" valueReference="238" description="Frontal fuselage drag area S_x^fus (m²)." causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="S_y_fus" valueReference="239" description="Side fuselage drag area S_y^fus (m²)." causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="10" start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="S_z_fus" valueReference="240" description="Vertical fuselage drag area S_z^fus (m²)." causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="10" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="S_ht" valueReference="241" description="Horizontal stabilizer area S_ht (m²)." causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="5" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S_vf" valueReference="242" description="Effective vertical fin area S_vf (m²)." causality="parameter" variability="fixed">
      <Real unit="m2" min="0" max="5" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="xi_s" valueReference="243" description="Damping ratio of the avionics suspension ξ^s (1)." causality="parameter" variability="fixed">
      <Real unit="1" min="1e-3" max="2" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="244" description="Air density ρ (kg/m³), sea-level standard atmosphere." causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.1" max="2" start="1.225"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="245" description="Gravitational acceleration g (m/s²)." causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.1" max="30" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="eta_w" valueReference="246" description="Gavrilets et al. (2003)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="2" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="I_rot_factor" valueReference="247" description="Rotating inertia as a multiple of I_β,mr (eq. 2.51: 2.5)." causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="100" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="300" description="sensed body velocity u (GPS-derived); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="301" description="sensed body velocity v (GPS-derived); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="302" description="sensed body velocity w (GPS-derived); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="303" description="sensed roll angle phi (attitude estimate); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="304" description="sensed pitch angle theta (attitude estimate); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="305" description="sensed heading psi (attitude estimate); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="306" description="sensed roll rate p (rate gyro); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="307" description="sensed pitch rate q (rate gyro); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="308" description="sensed yaw rate r (rate gyro); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="a1" valueReference="309" description="sensed longitudinal flapping a1, positive disc back; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="b1" valueReference="310" description="sensed lateral flapping b1, positive disc right; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="ax" valueReference="311" description="sensed body-axis acceleration du/dt as in thesis 4.5.6 (not the specific force an accelerometer reads); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ay" valueReference="312" description="sensed body-axis acceleration dv/dt as in thesis 4.5.6 (not the specific force an accelerometer reads); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="az" valueReference="313" description="sensed body-axis acceleration dw/dt as in thesis 4.5.6 (not the specific force an accelerometer reads); Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="p_dot" valueReference="314" description="sensed roll acceleration dp/dt; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot" valueReference="315" description="sensed pitch acceleration dq/dt; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="r_dot" valueReference="316" description="sensed yaw acceleration dr/dt; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a1_dot" valueReference="317" description="sensed longitudinal flapping rate da1/dt; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="b1_dot" valueReference="318" description="sensed lateral flapping rate db1/dt; Co-Simulation adds the configured sensor noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.u" valueReference="400" description="noise-free body velocity u (GPS-derived)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.v" valueReference="401" description="noise-free body velocity v (GPS-derived)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.w" valueReference="402" description="noise-free body velocity w (GPS-derived)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.phi" valueReference="403" description="noise-free roll angle phi (attitude estimate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="truth.theta" valueReference="404" description="noise-free pitch angle theta (attitude estimate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="truth.psi" valueReference="405" description="noise-free heading psi (attitude estimate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="truth.p" valueReference="406" description="noise-free roll rate p (rate gyro)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.q" valueReference="407" description="noise-free pitch rate q (rate gyro)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.r" valueReference="408" description="noise-free yaw rate r (rate gyro)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.a1" valueReference="409" description="noise-free longitudinal flapping a1, positive disc back" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="truth.b1" valueReference="410" description="noise-free lateral flapping b1, positive disc right" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="truth.ax" valueReference="411" description="noise-free body-axis acceleration du/dt as in thesis 4.5.6 (not the specific force an accelerometer reads)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.ay" valueReference="412" description="noise-free body-axis acceleration dv/dt as in thesis 4.5.6 (not the specific force an accelerometer reads)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.az" valueReference="413" description="noise-free body-axis acceleration dw/dt as in thesis 4.5.6 (not the specific force an accelerometer reads)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.p_dot" valueReference="414" description="noise-free roll acceleration dp/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.q_dot" valueReference="415" description="noise-free pitch acceleration dq/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.r_dot" valueReference="416" description="noise-free yaw acceleration dr/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.a1_dot" valueReference="417" description="noise-free longitudinal flapping rate da1/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.b1_dot" valueReference="418" description="noise-free lateral flapping rate db1/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_E" valueReference="500" description="north position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_E" valueReference="501" description="east position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_E" valueReference="502" description="down position (negative altitude)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="Omega" valueReference="503" description="main rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="504" description="main rotor thrust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="main_rotor.torque" valueReference="505" description="main rotor aerodynamic torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tail_rotor.thrust" valueReference="506" description="tail rotor thrust (to the left, against the main rotor torque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="engine.power" valueReference="507" description="engine shaft power" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="508" description="governed throttle" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="servo.lon" valueReference="509" description="longitudinal cyclic at the rotor (servo output)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="servo.lat" valueReference="510" description="lateral cyclic at the rotor (servo output)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="servo.col" valueReference="511" description="collective pitch at the rotor (servo output)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="servo.tail" valueReference="512" description="tail rotor pitch (servo output)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="gust.u" valueReference="513" description="turbulence along body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="gust.v" valueReference="514" description="turbulence along body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="gust.w" valueReference="515" description="turbulence along body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="airspeed" valueReference="516" description="air speed at the c.g." causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="inflow.lambda0" valueReference="517" description="main rotor inflow ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="governor.integrator" valueReference="600" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="gyro.integrator" valueReference="601" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.lon.x1" valueReference="602" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.lon.x2" valueReference="603" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.lon.z" valueReference="604" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.lat.x1" valueReference="605" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.lat.x2" valueReference="606" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.lat.z" valueReference="607" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.col.x1" valueReference="608" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.col.x2" valueReference="609" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.col.z" valueReference="610" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.tail.x1" valueReference="611" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.tail.x2" valueReference="612" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="servo.tail.z" valueReference="613" description="internal state (integrator or servo), a Model Exchange state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.u)" valueReference="700" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.v)" valueReference="701" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.w)" valueReference="702" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.p)" valueReference="703" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="108"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.q)" valueReference="704" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="109"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.r)" valueReference="705" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="110"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.phi)" valueReference="706" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="105"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.theta)" valueReference="707" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="106"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.psi)" valueReference="708" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="107"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_E)" valueReference="709" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="der(y_E)" valueReference="710" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="122"/>
    </ScalarVariable>
    <ScalarVariable name="der(z_E)" valueReference="711" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="123"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.a1)" valueReference="712" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(truth.b1)" valueReference="713" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(Omega)" valueReference="714" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="124"/>
    </ScalarVariable>
    <ScalarVariable name="der(governor.integrator)" valueReference="715" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(gyro.integrator)" valueReference="716" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.lon.x1)" valueReference="717" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.lon.x2)" valueReference="718" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.lon.z)" valueReference="719" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.lat.x1)" valueReference="720" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="144"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.lat.x2)" valueReference="721" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="145"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.lat.z)" valueReference="722" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="146"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.col.x1)" valueReference="723" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="147"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.col.x2)" valueReference="724" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="148"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.col.z)" valueReference="725" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="149"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.tail.x1)" valueReference="726" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="150"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.tail.x2)" valueReference="727" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="151"/>
    </ScalarVariable>
    <ScalarVariable name="der(servo.tail.z)" valueReference="728" description="state derivative" causality="local" variability="continuous" initial="calculated">
      <Real derivative="152"/>
    </ScalarVariable>
    <ScalarVariable name="trim.delta_lon" valueReference="800" description="longitudinal cyclic at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.delta_lat" valueReference="801" description="lateral cyclic at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.delta_col" valueReference="802" description="main rotor collective pitch at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.delta_ped" valueReference="803" description="tail rotor blade pitch at trim (held by the heading-lock gyro)" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.delta_thr" valueReference="804" description="throttle at trim (held by the governor)" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="trim.u" valueReference="805" description="body velocity u at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="trim.v" valueReference="806" description="body velocity v at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="trim.w" valueReference="807" description="body velocity w at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="trim.phi" valueReference="808" description="roll angle at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.theta" valueReference="809" description="pitch angle at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.psi" valueReference="810" description="heading at trim (north)" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.p" valueReference="811" description="roll rate at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="trim.q" valueReference="812" description="pitch rate at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="trim.r" valueReference="813" description="yaw rate at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="trim.a1" valueReference="814" description="longitudinal flapping at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.b1" valueReference="815" description="lateral flapping at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="trim.thrust" valueReference="816" description="main rotor thrust at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="trim.power" valueReference="817" description="engine power at trim" causality="calculatedParameter" variability="fixed">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="ref.X_u" valueReference="900" description="speed damping: du'/du" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.X_theta" valueReference="901" description="gravity in pitch: du'/dtheta" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.X_a1" valueReference="902" description="thrust tilt: du'/da1" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.X_b1" valueReference="903" description="du'/db1" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Y_v" valueReference="904" description="side-force damping: dv'/dv" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Y_phi" valueReference="905" description="gravity in roll: dv'/dphi" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Y_a1" valueReference="906" description="dv'/da1" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Y_b1" valueReference="907" description="thrust tilt: dv'/db1" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Z_w" valueReference="908" description="heave damping: dw'/dw" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Z_a1" valueReference="909" description="dw'/da1" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Z_b1" valueReference="910" description="dw'/db1" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.Z_col" valueReference="911" description="collective sensitivity: dw'/ddelta_col" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.L_u" valueReference="912" description="dp'/du" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="ref.L_v" valueReference="913" description="dihedral effect: dp'/dv" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="ref.L_a1" valueReference="914" description="dp'/da1" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.L_b1" valueReference="915" description="roll flapping spring: dp'/db1" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.L_col" valueReference="916" description="dp'/ddelta_col" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.M_u" valueReference="917" description="speed stability: dq'/du" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="ref.M_v" valueReference="918" description="dq'/dv" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="ref.M_a1" valueReference="919" description="pitch flapping spring: dq'/da1" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.M_b1" valueReference="920" description="dq'/db1" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.M_col" valueReference="921" description="collective to pitch: dq'/ddelta_col" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.N_v" valueReference="922" description="weathercock stability: dr'/dv" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="ref.N_r" valueReference="923" description="bare-airframe yaw damping: dr'/dr" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.N_col" valueReference="924" description="collective to yaw: dr'/ddelta_col" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.N_ped" valueReference="925" description="tail rotor pitch sensitivity: dr'/ddelta_ped" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.N_thr" valueReference="926" description="engine torque reaction: dr'/ddelta_thr" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ref.A_a1" valueReference="927" description="longitudinal flapping: da1'/da1 = -1/tau_e" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.A_lon" valueReference="928" description="longitudinal cyclic: da1'/ddelta_lon = A_lon/tau_e" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.B_b1" valueReference="929" description="lateral flapping: db1'/db1 = -1/tau_e" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.B_lat" valueReference="930" description="lateral cyclic: db1'/ddelta_lat = B_lat/tau_e" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="ref.N_r_gyro" valueReference="931" description="yaw damping with the gyro's proportional path: N_r - N_ped gyro_Kp" causality="calculatedParameter" variability="fixed">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.X_u" valueReference="1000" description="speed damping: du'/du, in effect now: ref.X_u with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.X_theta" valueReference="1001" description="gravity in pitch: du'/dtheta, in effect now: ref.X_theta with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.X_a1" valueReference="1002" description="thrust tilt: du'/da1, in effect now: ref.X_a1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.X_b1" valueReference="1003" description="du'/db1, in effect now: ref.X_b1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Y_v" valueReference="1004" description="side-force damping: dv'/dv, in effect now: ref.Y_v with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Y_phi" valueReference="1005" description="gravity in roll: dv'/dphi, in effect now: ref.Y_phi with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Y_a1" valueReference="1006" description="dv'/da1, in effect now: ref.Y_a1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Y_b1" valueReference="1007" description="thrust tilt: dv'/db1, in effect now: ref.Y_b1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Z_w" valueReference="1008" description="heave damping: dw'/dw, in effect now: ref.Z_w with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Z_a1" valueReference="1009" description="dw'/da1, in effect now: ref.Z_a1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Z_b1" valueReference="1010" description="dw'/db1, in effect now: ref.Z_b1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.Z_col" valueReference="1011" description="collective sensitivity: dw'/ddelta_col, in effect now: ref.Z_col with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.L_u" valueReference="1012" description="dp'/du, in effect now: ref.L_u with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="truth.L_v" valueReference="1013" description="dihedral effect: dp'/dv, in effect now: ref.L_v with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="truth.L_a1" valueReference="1014" description="dp'/da1, in effect now: ref.L_a1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.L_b1" valueReference="1015" description="roll flapping spring: dp'/db1, in effect now: ref.L_b1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.L_col" valueReference="1016" description="dp'/ddelta_col, in effect now: ref.L_col with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.M_u" valueReference="1017" description="speed stability: dq'/du, in effect now: ref.M_u with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="truth.M_v" valueReference="1018" description="dq'/dv, in effect now: ref.M_v with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="truth.M_a1" valueReference="1019" description="pitch flapping spring: dq'/da1, in effect now: ref.M_a1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.M_b1" valueReference="1020" description="dq'/db1, in effect now: ref.M_b1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.M_col" valueReference="1021" description="collective to pitch: dq'/ddelta_col, in effect now: ref.M_col with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.N_v" valueReference="1022" description="weathercock stability: dr'/dv, in effect now: ref.N_v with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/(m.s)"/>
    </ScalarVariable>
    <ScalarVariable name="truth.N_r" valueReference="1023" description="bare-airframe yaw damping: dr'/dr, in effect now: ref.N_r with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.N_col" valueReference="1024" description="collective to yaw: dr'/ddelta_col, in effect now: ref.N_col with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.N_ped" valueReference="1025" description="tail rotor pitch sensitivity: dr'/ddelta_ped, in effect now: ref.N_ped with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.N_thr" valueReference="1026" description="engine torque reaction: dr'/ddelta_thr, in effect now: ref.N_thr with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="truth.A_a1" valueReference="1027" description="longitudinal flapping: da1'/da1 = -1/tau_e, in effect now: ref.A_a1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.A_lon" valueReference="1028" description="longitudinal cyclic: da1'/ddelta_lon = A_lon/tau_e, in effect now: ref.A_lon with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.B_b1" valueReference="1029" description="lateral flapping: db1'/db1 = -1/tau_e, in effect now: ref.B_b1 with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.B_lat" valueReference="1030" description="lateral cyclic: db1'/ddelta_lat = B_lat/tau_e, in effect now: ref.B_lat with the exact effect of the fault inputs now applied (eff_* scale their control's column, fault_hub_stiffness the hub spring in L_b1 and M_a1, fault_engine_power N_thr); what an estimate should be compared with" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="truth.N_r_gyro" valueReference="1031" description="yaw damping with the gyro's proportional path, in effect now (faults applied)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="83" dependencies="102"/>
      <Unknown index="84" dependencies="103"/>
      <Unknown index="85" dependencies="104"/>
      <Unknown index="86" dependencies="105"/>
      <Unknown index="87" dependencies="106"/>
      <Unknown index="88" dependencies="107"/>
      <Unknown index="89" dependencies="108"/>
      <Unknown index="90" dependencies="109"/>
      <Unknown index="91" dependencies="110"/>
      <Unknown index="92" dependencies="111"/>
      <Unknown index="93" dependencies="112"/>
      <Unknown index="94" dependencies="12 13 14 102 103 104 105 106 107 109 110 111 124 147 149"/>
      <Unknown index="95" dependencies="12 13 14 102 103 104 105 106 107 108 109 110 112 124 147 149 150 152"/>
      <Unknown index="96" dependencies="12 13 14 102 103 104 105 106 107 108 109 124 147 149"/>
      <Unknown index="97" dependencies="10 12 13 14 102 103 104 105 106 107 108 109 110 112 124 147 149 150 152"/>
      <Unknown index="98" dependencies="10 12 13 14 102 103 104 105 106 107 108 109 110 111 124 147 149"/>
      <Unknown index="99" dependencies="5 11 12 13 14 102 103 104 105 106 107 108 109 110 124 139 147 149 150 152"/>
      <Unknown index="100" dependencies="12 13 14 102 103 104 105 106 107 109 111 124 141 143 147 149"/>
      <Unknown index="101" dependencies="12 13 14 102 103 104 105 106 107 108 112 124 144 146 147 149"/>
      <Unknown index="102" dependencies="102"/>
      <Unknown index="103" dependencies="103"/>
      <Unknown index="104" dependencies="104"/>
      <Unknown index="105" dependencies="105"/>
      <Unknown index="106" dependencies="106"/>
      <Unknown index="107" dependencies="107"/>
      <Unknown index="108" dependencies="108"/>
      <Unknown index="109" dependencies="109"/>
      <Unknown index="110" dependencies="110"/>
      <Unknown index="111" dependencies="111"/>
      <Unknown index="112" dependencies="112"/>
      <Unknown index="113" dependencies="12 13 14 102 103 104 105 106 107 109 110 111 124 147 149"/>
      <Unknown index="114" dependencies="12 13 14 102 103 104 105 106 107 108 109 110 112 124 147 149 150 152"/>
      <Unknown index="115" dependencies="12 13 14 102 103 104 105 106 107 108 109 124 147 149"/>
      <Unknown index="116" dependencies="10 12 13 14 102 103 104 105 106 107 108 109 110 112 124 147 149 150 152"/>
      <Unknown index="117" dependencies="10 12 13 14 102 103 104 105 106 107 108 109 110 111 124 147 149"/>
      <Unknown index="118" dependencies="5 11 12 13 14 102 103 104 105 106 107 108 109 110 124 139 147 149 150 152"/>
      <Unknown index="119" dependencies="12 13 14 102 103 104 105 106 107 109 111 124 141 143 147 149"/>
      <Unknown index="120" dependencies="12 13 14 102 103 104 105 106 107 108 112 124 144 146 147 149"/>
      <Unknown index="121" dependencies="121"/>
      <Unknown index="122" dependencies="122"/>
      <Unknown index="123" dependencies="123"/>
      <Unknown index="124" dependencies="124"/>
      <Unknown index="125" dependencies="12 13 14 102 103 104 105 106 107 124 147 149"/>
      <Unknown index="126" dependencies="12 13 14 102 103 104 105 106 107 124 147 149"/>
      <Unknown index="127" dependencies="12 13 14 102 103 104 105 106 107 108 109 110 124 147 149 150 152"/>
      <Unknown index="128" dependencies="5 11 124 139"/>
      <Unknown index="129" dependencies="5 124 139"/>
      <Unknown index="130" dependencies="141 143"/>
      <Unknown index="131" dependencies="144 146"/>
      <Unknown index="132" dependencies="147 149"/>
      <Unknown index="133" dependencies="150 152"/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies="12 13 14 102 103 104 105 106 107"/>
      <Unknown index="138" dependencies="12 13 14 102 103 104 105 106 107 124 147 149"/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies="8"/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies="10"/>
      <Unknown index="248" dependencies="8"/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies="10"/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies="8"/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies="8"/>
      <Unknown index="257" dependencies="9"/>
      <Unknown index="258" dependencies="11"/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies="6"/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies="7"/>
      <Unknown index="263" dependencies="9"/>
    </Outputs>
    <Derivatives>
      <Unknown index="153" dependencies="12 13 14 102 103 104 105 106 107 109 110 111 124 147 149"/>
      <Unknown index="154" dependencies="12 13 14 102 103 104 105 106 107 108 109 110 112 124 147 149 150 152"/>
      <Unknown index="155" dependencies="12 13 14 102 103 104 105 106 107 108 109 124 147 149"/>
      <Unknown index="156" dependencies="10 12 13 14 102 103 104 105 106 107 108 109 110 112 124 147 149 150 152"/>
      <Unknown index="157" dependencies="10 12 13 14 102 103 104 105 106 107 108 109 110 111 124 147 149"/>
      <Unknown index="158" dependencies="5 11 12 13 14 102 103 104 105 106 107 108 109 110 124 139 147 149 150 152"/>
      <Unknown index="159" dependencies="105 106 108 109 110"/>
      <Unknown index="160" dependencies="105 109 110"/>
      <Unknown index="161" dependencies="105 106 109 110"/>
      <Unknown index="162" dependencies="102 103 104 105 106 107"/>
      <Unknown index="163" dependencies="102 103 104 105 106 107"/>
      <Unknown index="164" dependencies="102 103 104 105 106"/>
      <Unknown index="165" dependencies="12 13 14 102 103 104 105 106 107 109 111 124 141 143 147 149"/>
      <Unknown index="166" dependencies="12 13 14 102 103 104 105 106 107 108 112 124 144 146 147 149"/>
      <Unknown index="167" dependencies="5 11 12 13 14 102 103 104 105 106 107 108 109 110 124 139 147 149 150 152"/>
      <Unknown index="168" dependencies="124"/>
      <Unknown index="169" dependencies="4 110"/>
      <Unknown index="170" dependencies="142"/>
      <Unknown index="171" dependencies="1 6 141 142"/>
      <Unknown index="172" dependencies="141 143"/>
      <Unknown index="173" dependencies="145"/>
      <Unknown index="174" dependencies="2 7 144 145"/>
      <Unknown index="175" dependencies="144 146"/>
      <Unknown index="176" dependencies="148"/>
      <Unknown index="177" dependencies="3 8 147 148"/>
      <Unknown index="178" dependencies="147 149"/>
      <Unknown index="179" dependencies="151"/>
      <Unknown index="180" dependencies="4 9 110 140 150 151"/>
      <Unknown index="181" dependencies="150 152"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
