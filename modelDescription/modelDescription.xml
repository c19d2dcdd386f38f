<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OmegaCable" guid="{d2df444a-c4de-89d8-bcb7-0de20d92b761}" description="SSPS-OMEGA parallel cable mechanism: attitudes, cable lengths and tensions (SPEC.md)" author="omega-cable contributors" version="0.1.0" copyright="omega-cable contributors" license="MIT OR Apache-2.0" generationTool="omega-cable 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="OmegaCable" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="OmegaCable" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="h" factor="2.777777777777778E-4"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="m/h" factor="3600"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m3/s2">
      <BaseUnit m="3" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/h" factor="206264.80624709636"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/h2" factor="742553302.4895469"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages of calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls returning fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls returning fmi2Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages of calls returning fmi2Fatal (always reported)"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logFmiCalls" description="Trace of FMI function calls"/>
    <Category name="logTension" description="Tension allocation diagnostics (degenerate problems solved by a fallback)"/>
    <Category name="logConditions" description="Infeasible tension problems and capacity margins below marginWarningForce, when conditionStatus = 1 (OK)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="86400" tolerance="1E-6" stepSize="360"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time t" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="phi" valueReference="1" description="Antenna attachment angle phi from +Y_b (SPEC 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="5E-324" max="1.5707963267948963" start="0.8726646259971648"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="theta" valueReference="2" description="Concentrator attachment azimuth theta (SPEC 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="5E-324" max="1.5707963267948963" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="latitude" valueReference="3" description="Concentrator attachment latitude lambda (SPEC 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="5E-324" max="1.5707963267948963" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="concentratorRadius" valueReference="4" description="Concentrator sphere radius R_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5E-324" start="1500"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="antennaRadius" valueReference="5" description="Antenna disc radius R_B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5E-324" start="500"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="concentratorMass" valueReference="6" description="Concentrator mass M_1 (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5E-324" start="3.53E6"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="concentratorInertia[1]" valueReference="7" description="Concentrator principal inertia I_xx in frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5E-324" start="1.68E13"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="concentratorInertia[2]" valueReference="8" description="Concentrator principal inertia I_yy in frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5E-324" start="1.96E13"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="concentratorInertia[3]" valueReference="9" description="Concentrator principal inertia I_zz in frame 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5E-324" start="1.68E13"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="pvMass" valueReference="10" description="PV array mass M_2 (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5E-324" start="2.01E6"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="pvInertia[1]" valueReference="11" description="PV array principal inertia I_xx in frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5E-324" start="8.61E6"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="pvInertia[2]" valueReference="12" description="PV array principal inertia I_yy in frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5E-324" start="27300"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="pvInertia[3]" valueReference="13" description="PV array principal inertia I_zz in frame 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5E-324" start="8.61E6"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="pvOffset" valueReference="14" description="Offset d2 of the PV centre of mass along -Z_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="orbitRate" valueReference="15" description="Orbit (= Earth rotation) rate omega_E" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/h" min="5E-324" start="7.27220521664304E-5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="obliquity" valueReference="16" description="Obliquity of the ecliptic epsilon" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.5707963267948963" start="0.40898882138400455"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="mu" valueReference="17" description="Gravitational parameter mu of the Earth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s2" min="5E-324" start="3.986004418E14"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="gravityModel" valueReference="18" description="Gravity model (SPEC 5): 1 uniform (uniform field, no gravity-gradient torque (the paper&apos;s case)), 2 gradient (point-mass gravity and gravity-gradient torque)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="allocator" valueReference="19" description="Tension allocator (SPEC 6, issue 14): 1 exact (exact 2-D null-space QP, minimum variance), 2 clarabel (Clarabel interior-point QP, the reference solver of exact), 3 min-norm (minimum 2-norm sum F_j^2 (exact 2-D QP)), 4 centroid (area centroid of the feasible polygon (exact)), 5 chebyshev (Chebyshev centre of the feasible polygon (exact LP)), 6 four-norm (sum (F_j - F*)^4 about the target (2-D Newton, 1e-12)), 7 rate-limited (minimum variance with |dF_j| &lt;= delta1 dt/360 s per step (exact))" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="7" start="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="conditionStatus" valueReference="20" description="FMI status of a call that meets a condition (tension problem infeasible, capacity margin below marginWarningForce; the outputs tensionFeasible, tensionResidual and intervalMinCapacityMargin show it whatever the status): 1 ok (return OK; the message goes to logConditions (logging on)), 2 warning (return Warning; the message goes to logStatusWarning), 3 error (return Error; the instance goes to the error state)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tensionTarget" valueReference="21" description="Target tension F* (Eq. 29)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="5E-324" start="200"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tensionMin" valueReference="22" description="Minimum tension F_min (pretension, Eq. 28)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="5E-324" start="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="tensionMax" valueReference="23" description="Maximum tension F_max (Eq. 28)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="5E-324" start="1E3"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="delta1" valueReference="24" description="Bound delta1 on the tension step (Eq. 32)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="5E-324" start="2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="delta2" valueReference="25" description="Bound delta2 on the tension second difference (Eq. 32)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="5E-324" start="2"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="timeOrigin" valueReference="26" description="Time t_0 at which X_b and X_1 lie on the equinox line; the attitude law is evaluated at t - t_0 (SPEC 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="h" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cableStiffness" valueReference="27" description="Axial stiffness EA of each cable for the unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T - T_ref))); the default (largest double) is a rigid cable (SPEC 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="5E-324" start="1.7976931348623157E308"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="thermalExpansion" valueReference="28" description="Thermal expansion coefficient alpha_T of each cable (negative for aramid, UHMWPE, carbon fibre); |alpha_T| &lt; 1e-3 1/K and T, T_ref &lt;= 1000 K keep 1 + alpha_T (T - T_ref) &gt; 0; 0 = no thermal strain (SPEC 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="-9.999999999999998E-4" max="9.999999999999998E-4" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="referenceTemperature" valueReference="29" description="Reference temperature T_ref at which the unstretched lengths are measured (20 degC, the usual metrology reference; SPEC 12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="marginWarningForce" valueReference="30" description="Disturbance force (any direction) the design must carry: when &gt; 0, each pass of intervalMinCapacityMargin below it is reported once, with the status conditionStatus chooses (0, the default: never)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="externalForce[1]" valueReference="100" description="External force on concentrator + PV, X_b component" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="externalForce[2]" valueReference="101" description="External force on concentrator + PV, Y_b component" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="externalForce[3]" valueReference="102" description="External force on concentrator + PV, Z_b component" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="externalTorque[1]" valueReference="103" description="External torque about O_b, X_b component" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="externalTorque[2]" valueReference="104" description="External torque about O_b, Y_b component" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="externalTorque[3]" valueReference="105" description="External torque about O_b, Z_b component" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="cableTemperature[1]" valueReference="106" description="Temperature T_1 of cable 1 for its thermal strain alpha_T (T_1 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="cableTemperature[2]" valueReference="107" description="Temperature T_2 of cable 2 for its thermal strain alpha_T (T_2 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="cableTemperature[3]" valueReference="108" description="Temperature T_3 of cable 3 for its thermal strain alpha_T (T_3 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="cableTemperature[4]" valueReference="109" description="Temperature T_4 of cable 4 for its thermal strain alpha_T (T_4 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cableTemperature[5]" valueReference="110" description="Temperature T_5 of cable 5 for its thermal strain alpha_T (T_5 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cableTemperature[6]" valueReference="111" description="Temperature T_6 of cable 6 for its thermal strain alpha_T (T_6 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cableTemperature[7]" valueReference="112" description="Temperature T_7 of cable 7 for its thermal strain alpha_T (T_7 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cableTemperature[8]" valueReference="113" description="Temperature T_8 of cable 8 for its thermal strain alpha_T (T_8 - T_ref) (SPEC 12)" causality="input" variability="continuous">
      <Real unit="K" min="5E-324" max="1E3" start="293.15"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="concentrator.alpha" valueReference="200" description="Concentrator x-y-z Euler angle alpha relative to the body frame b" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="concentrator.beta" valueReference="201" description="Concentrator x-y-z Euler angle beta relative to the body frame b" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="concentrator.gamma" valueReference="202" description="Concentrator x-y-z Euler angle gamma relative to the body frame b" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="concentrator.alphaRate" valueReference="203" description="Time derivative of alpha" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/h"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="concentrator.betaRate" valueReference="204" description="Time derivative of beta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/h"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="concentrator.gammaRate" valueReference="205" description="Time derivative of gamma" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/h"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="concentrator.alphaAcc" valueReference="206" description="Second time derivative of alpha" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/h2"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="concentrator.betaAcc" valueReference="207" description="Second time derivative of beta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/h2"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="concentrator.gammaAcc" valueReference="208" description="Second time derivative of gamma" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/h2"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="pv.alpha" valueReference="210" description="PV array z-x-y Euler angle alpha relative to the body frame b" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="pv.beta" valueReference="211" description="PV array z-x-y Euler angle beta relative to the body frame b" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="pv.gamma" valueReference="212" description="PV array z-x-y Euler angle gamma relative to the body frame b" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="pv.alphaRate" valueReference="213" description="Time derivative of alpha" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/h"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="pv.betaRate" valueReference="214" description="Time derivative of beta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/h"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="pv.gammaRate" valueReference="215" description="Time derivative of gamma" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/h"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="pv.alphaAcc" valueReference="216" description="Second time derivative of alpha" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/h2"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="pv.betaAcc" valueReference="217" description="Second time derivative of beta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/h2"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="pv.gammaAcc" valueReference="218" description="Second time derivative of gamma" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/h2"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="cable[1].length" valueReference="300" description="Length L_1 of cable 1 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="cable[1].lengthRate" valueReference="301" description="Length rate of cable 1 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="cable[1].tension" valueReference="302" description="Tension F_1 of cable 1 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="cable[1].unstretchedLength" valueReference="303" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_1 - T_ref))) winch 1 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="cable[1].unstretchedLengthRate" valueReference="304" description="Rate of L0 of cable 1: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="cable[1].winchPower" valueReference="305" description="Mechanical power P = -F dL/dt of winch 1: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="cable[2].length" valueReference="310" description="Length L_2 of cable 2 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="cable[2].lengthRate" valueReference="311" description="Length rate of cable 2 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="cable[2].tension" valueReference="312" description="Tension F_2 of cable 2 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="cable[2].unstretchedLength" valueReference="313" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_2 - T_ref))) winch 2 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="cable[2].unstretchedLengthRate" valueReference="314" description="Rate of L0 of cable 2: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="cable[2].winchPower" valueReference="315" description="Mechanical power P = -F dL/dt of winch 2: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="cable[3].length" valueReference="320" description="Length L_3 of cable 3 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="cable[3].lengthRate" valueReference="321" description="Length rate of cable 3 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="cable[3].tension" valueReference="322" description="Tension F_3 of cable 3 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="cable[3].unstretchedLength" valueReference="323" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_3 - T_ref))) winch 3 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="cable[3].unstretchedLengthRate" valueReference="324" description="Rate of L0 of cable 3: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="cable[3].winchPower" valueReference="325" description="Mechanical power P = -F dL/dt of winch 3: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="cable[4].length" valueReference="330" description="Length L_4 of cable 4 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="cable[4].lengthRate" valueReference="331" description="Length rate of cable 4 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="cable[4].tension" valueReference="332" description="Tension F_4 of cable 4 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="cable[4].unstretchedLength" valueReference="333" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_4 - T_ref))) winch 4 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="cable[4].unstretchedLengthRate" valueReference="334" description="Rate of L0 of cable 4: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="cable[4].winchPower" valueReference="335" description="Mechanical power P = -F dL/dt of winch 4: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="cable[5].length" valueReference="340" description="Length L_5 of cable 5 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="cable[5].lengthRate" valueReference="341" description="Length rate of cable 5 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="cable[5].tension" valueReference="342" description="Tension F_5 of cable 5 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="cable[5].unstretchedLength" valueReference="343" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_5 - T_ref))) winch 5 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="cable[5].unstretchedLengthRate" valueReference="344" description="Rate of L0 of cable 5: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="cable[5].winchPower" valueReference="345" description="Mechanical power P = -F dL/dt of winch 5: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="cable[6].length" valueReference="350" description="Length L_6 of cable 6 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="cable[6].lengthRate" valueReference="351" description="Length rate of cable 6 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="cable[6].tension" valueReference="352" description="Tension F_6 of cable 6 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="cable[6].unstretchedLength" valueReference="353" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_6 - T_ref))) winch 6 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="cable[6].unstretchedLengthRate" valueReference="354" description="Rate of L0 of cable 6: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="cable[6].winchPower" valueReference="355" description="Mechanical power P = -F dL/dt of winch 6: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="cable[7].length" valueReference="360" description="Length L_7 of cable 7 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="cable[7].lengthRate" valueReference="361" description="Length rate of cable 7 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="cable[7].tension" valueReference="362" description="Tension F_7 of cable 7 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="cable[7].unstretchedLength" valueReference="363" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_7 - T_ref))) winch 7 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="cable[7].unstretchedLengthRate" valueReference="364" description="Rate of L0 of cable 7: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="cable[7].winchPower" valueReference="365" description="Mechanical power P = -F dL/dt of winch 7: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="cable[8].length" valueReference="370" description="Length L_8 of cable 8 (Eq. 17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="cable[8].lengthRate" valueReference="371" description="Length rate of cable 8 (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="cable[8].tension" valueReference="372" description="Tension F_8 of cable 8 (Eq. 29)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="cable[8].unstretchedLength" valueReference="373" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_8 - T_ref))) winch 8 must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="cable[8].unstretchedLengthRate" valueReference="374" description="Rate of L0 of cable 8: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="m/h"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="cable[8].winchPower" valueReference="375" description="Mechanical power P = -F dL/dt of winch 8: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="wrench.force[1]" valueReference="400" description="Force the cables must supply, X_b (external input subtracted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="wrench.force[2]" valueReference="401" description="Force the cables must supply, Y_b (external input subtracted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="wrench.force[3]" valueReference="402" description="Force the cables must supply, Z_b (external input subtracted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="wrench.torque[1]" valueReference="403" description="Torque about O_b the cables must supply, X_b" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="wrench.torque[2]" valueReference="404" description="Torque about O_b the cables must supply, Y_b" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="wrench.torque[3]" valueReference="405" description="Torque about O_b the cables must supply, Z_b" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="tensionFeasible" valueReference="410" description="A tension within the bounds supplies the required wrench" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="tensionResidual" valueReference="411" description="Equality residual |J_b F - W|" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="maxTensionStep" valueReference="412" description="Running max |F_j(t+dt) - F_j(t)| over communication points (Eq. 30)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="maxTensionSecondDifference" valueReference="413" description="Running max |F_j(t+dt) - 2F_j(t) + F_j(t-dt)| (Eq. 31)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="tensionContinuous" valueReference="414" description="Eq. 32 holds so far (steps &lt;= delta1, second differences &lt;= delta2)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="reservedCableLength" valueReference="415" description="Running sum over cables of max_t L_j (Eq. 33)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m" min="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="winchPower" valueReference="416" description="Total winch power sum_j P_j, P_j = -F_j dL_j/dt (positive: the winches do work on the cables; 0 to round-off when W = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="winchPowerDrawn" valueReference="417" description="Power drawn by winch motors without regeneration, sum_j max(P_j, 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" min="0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="winchEnergy" valueReference="418" description="Running signed winch energy, integral of sum_j P_j dt since the start (trapezoid rule over communication points)" causality="output" variability="discrete" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="winchEnergyDrawn" valueReference="419" description="Running drawn winch energy, integral of sum_j max(P_j, 0) dt since the start (trapezoid rule over communication points)" causality="output" variability="discrete" initial="calculated">
      <Real unit="J" min="0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="capacityMargin" valueReference="420" description="SPEC 11 capacity margin of the required wrench in the norm |(F, T/R_1)|: distance to the boundary of the available wrench set, negative outside" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="solarPressureMargin" valueReference="421" description="Largest additional external force along -s (away from the paper&apos;s Sun, SPEC 10) the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="axisMarginPositive[1]" valueReference="422" description="Largest additional external force along +X_b the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="axisMarginPositive[2]" valueReference="423" description="Largest additional external force along +Y_b the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="axisMarginPositive[3]" valueReference="424" description="Largest additional external force along +Z_b the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="axisMarginNegative[1]" valueReference="425" description="Largest additional external force along -X_b the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="axisMarginNegative[2]" valueReference="426" description="Largest additional external force along -Y_b the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="axisMarginNegative[3]" valueReference="427" description="Largest additional external force along -Z_b the cables carry" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="minCapacityMargin" valueReference="430" description="Running min of capacityMargin over communication points" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="minSolarPressureMargin" valueReference="431" description="Running min of solarPressureMargin: largest constant Sun-following force carried at every communication point so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="minAxisMarginPositive[1]" valueReference="432" description="Running min of axisMarginPositive: largest constant force along +X_b carried so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="minAxisMarginPositive[2]" valueReference="433" description="Running min of axisMarginPositive: largest constant force along +Y_b carried so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="minAxisMarginPositive[3]" valueReference="434" description="Running min of axisMarginPositive: largest constant force along +Z_b carried so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="minAxisMarginNegative[1]" valueReference="435" description="Running min of axisMarginNegative: largest constant force along -X_b carried so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="minAxisMarginNegative[2]" valueReference="436" description="Running min of axisMarginNegative: largest constant force along -Y_b carried so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="minAxisMarginNegative[3]" valueReference="437" description="Running min of axisMarginNegative: largest constant force along -Z_b carried so far" causality="output" variability="discrete" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="rateLimitHeld" valueReference="438" description="Rate-limited allocator: |F_j(t) - F_j(t_prev)| &lt;= delta1 dt/360 s held at this step (always true for the other allocators)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="intervalMinCapacityMargin" valueReference="440" description="Continuous-time minimum of capacityMargin over the last communication interval (refined between the points to 1e-4 N or 1 ms, inputs held; a pass below marginWarningForce is reported once, with the status conditionStatus chooses)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="66" dependencies="32 33 34 35 36 37"/>
      <Unknown index="67" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="68" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="69" dependencies="32 33 34 35 36 37"/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies="32 33 34 35 36 37"/>
      <Unknown index="73" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="74" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="75" dependencies="32 33 34 35 36 37"/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies="32 33 34 35 36 37"/>
      <Unknown index="79" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="80" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="81" dependencies="32 33 34 35 36 37"/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies="32 33 34 35 36 37"/>
      <Unknown index="85" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="86" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="87" dependencies="32 33 34 35 36 37"/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies="32 33 34 35 36 37"/>
      <Unknown index="91" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="92" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="93" dependencies="32 33 34 35 36 37"/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies="32 33 34 35 36 37"/>
      <Unknown index="97" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="98" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="99" dependencies="32 33 34 35 36 37"/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies="32 33 34 35 36 37"/>
      <Unknown index="103" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="104" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="105" dependencies="32 33 34 35 36 37"/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies="32 33 34 35 36 37"/>
      <Unknown index="109" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="110" dependencies="32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="111" dependencies="32 33 34 35 36 37"/>
      <Unknown index="112" dependencies="32 33 34 35 36 37"/>
      <Unknown index="113" dependencies="32 33 34 35 36 37"/>
      <Unknown index="114" dependencies="32 33 34 35 36 37"/>
      <Unknown index="115" dependencies="32 33 34 35 36 37"/>
      <Unknown index="116" dependencies="32 33 34 35 36 37"/>
      <Unknown index="117" dependencies="32 33 34 35 36 37"/>
      <Unknown index="118" dependencies="32 33 34 35 36 37"/>
      <Unknown index="119" dependencies="32 33 34 35 36 37"/>
      <Unknown index="120" dependencies="32 33 34 35 36 37"/>
      <Unknown index="121" dependencies="32 33 34 35 36 37"/>
      <Unknown index="122" dependencies="32 33 34 35 36 37"/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies="32 33 34 35 36 37"/>
      <Unknown index="125" dependencies="32 33 34 35 36 37"/>
      <Unknown index="126" dependencies="32 33 34 35 36 37"/>
      <Unknown index="127" dependencies="32 33 34 35 36 37"/>
      <Unknown index="128" dependencies="32 33 34 35 36 37"/>
      <Unknown index="129" dependencies="32 33 34 35 36 37"/>
      <Unknown index="130" dependencies="32 33 34 35 36 37"/>
      <Unknown index="131" dependencies="32 33 34 35 36 37"/>
      <Unknown index="132" dependencies="32 33 34 35 36 37"/>
      <Unknown index="133" dependencies="32 33 34 35 36 37"/>
      <Unknown index="134" dependencies="32 33 34 35 36 37"/>
      <Unknown index="135" dependencies="32 33 34 35 36 37"/>
      <Unknown index="136" dependencies="32 33 34 35 36 37"/>
      <Unknown index="137" dependencies="32 33 34 35 36 37"/>
      <Unknown index="138" dependencies="32 33 34 35 36 37"/>
      <Unknown index="139" dependencies="32 33 34 35 36 37"/>
      <Unknown index="140" dependencies="32 33 34 35 36 37"/>
      <Unknown index="141" dependencies="32 33 34 35 36 37"/>
      <Unknown index="142" dependencies="32 33 34 35 36 37"/>
      <Unknown index="143" dependencies="32 33 34 35 36 37"/>
      <Unknown index="144" dependencies="32 33 34 35 36 37"/>
      <Unknown index="145" dependencies="32 33 34 35 36 37"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="46" dependencies="16 17 27"/>
      <Unknown index="47" dependencies="16 17 27"/>
      <Unknown index="48" dependencies="16 17 27"/>
      <Unknown index="49" dependencies="16 17 27"/>
      <Unknown index="50" dependencies="16 17 27"/>
      <Unknown index="51" dependencies="16 17 27"/>
      <Unknown index="52" dependencies="16 17 27"/>
      <Unknown index="53" dependencies="16 17 27"/>
      <Unknown index="54" dependencies="16 17 27"/>
      <Unknown index="55" dependencies="16 17 27"/>
      <Unknown index="56" dependencies="16 17 27"/>
      <Unknown index="57" dependencies="16 17 27"/>
      <Unknown index="58" dependencies="16 17 27"/>
      <Unknown index="59" dependencies="16 17 27"/>
      <Unknown index="60" dependencies="16 17 27"/>
      <Unknown index="61" dependencies="16 17 27"/>
      <Unknown index="62" dependencies="16 17 27"/>
      <Unknown index="63" dependencies="16 17 27"/>
      <Unknown index="64" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="65" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="66" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="67" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="68" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="69" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="70" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="71" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="72" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="73" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="74" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="75" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="76" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="77" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="78" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="79" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="80" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="81" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="82" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="83" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="84" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="85" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="86" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="87" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="88" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="89" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="90" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="91" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="92" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="93" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="94" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="95" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="96" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="97" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="98" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="99" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="100" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="101" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="102" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="103" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="104" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="105" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="106" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="107" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="108" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="109" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="110" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 28 29 30 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
      <Unknown index="111" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="112" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="113" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="114" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="115" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="116" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="117" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="118" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="119" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="120" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="121" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="122" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="123" dependencies="2 3 4 5 6 16 17 27"/>
      <Unknown index="124" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="125" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="126" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="127" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="128" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="129" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="130" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="131" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="132" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="133" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="134" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="135" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="136" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="137" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="138" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="139" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="140" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="141" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="142" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="143" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="144" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
      <Unknown index="145" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 22 23 24 25 26 27 32 33 34 35 36 37"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
