<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OmegaCable" instantiationToken="{508dc40c-b5f0-82b2-8477-8b969e08cb72}" description="SSPS-OMEGA parallel cable mechanism: attitudes, cable lengths and tensions (SPEC.md)" author="omega-cable contributors" version="0.1.0" copyright="omega-cable contributors" license="MIT OR Apache-2.0" generationTool="omega-cable 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="OmegaCable" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
  <TypeDefinitions>
    <EnumerationType name="GravityModel">
      <Item name="uniform" value="1" description="uniform field, no gravity-gradient torque (the paper&apos;s case)"/>
      <Item name="gradient" value="2" description="point-mass gravity and gravity-gradient torque"/>
    </EnumerationType>
    <EnumerationType name="Allocator">
      <Item name="exact" value="1" description="exact 2-D null-space QP, minimum variance"/>
      <Item name="clarabel" value="2" description="Clarabel interior-point QP, the reference solver of exact"/>
      <Item name="min-norm" value="3" description="minimum 2-norm sum F_j^2 (exact 2-D QP)"/>
      <Item name="centroid" value="4" description="area centroid of the feasible polygon (exact)"/>
      <Item name="chebyshev" value="5" description="Chebyshev centre of the feasible polygon (exact LP)"/>
      <Item name="four-norm" value="6" description="sum (F_j - F*)^4 about the target (2-D Newton, 1e-12)"/>
      <Item name="rate-limited" value="7" description="minimum variance with |dF_j| &lt;= delta1 dt/360 s per step (exact)"/>
    </EnumerationType>
    <EnumerationType name="ConditionStatus">
      <Item name="ok" value="1" description="return OK; the message goes to logConditions (logging on)"/>
      <Item name="warning" value="2" description="return Warning; the message goes to logStatusWarning"/>
      <Item name="error" value="3" description="return Error; the instance goes to the error state"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages of calls returning fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls returning fmi3Discard"/>
    <Category name="logStatusError" description="Messages of calls returning fmi3Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages of calls returning fmi3Fatal (always reported)"/>
    <Category name="logAll" description="Enables every category"/>
    <Category name="logFmiCalls" description="Trace of FMI function calls"/>
    <Category name="logTension" description="Tension allocation diagnostics (degenerate problems solved by a fallback)"/>
    <Category name="logConditions" description="Infeasible tension problems and capacity margins below marginWarningForce, when conditionStatus = 1 (OK)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="86400" tolerance="1E-6" stepSize="360"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time t" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="phi" valueReference="1" description="Antenna attachment angle phi from +Y_b (SPEC 3)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="5E-324" max="1.5707963267948963" start="0.8726646259971648"/>
    <Float64 name="theta" valueReference="2" description="Concentrator attachment azimuth theta (SPEC 3)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="5E-324" max="1.5707963267948963" start="1.0471975511965976"/>
    <Float64 name="latitude" valueReference="3" description="Concentrator attachment latitude lambda (SPEC 3)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="5E-324" max="1.5707963267948963" start="1.0471975511965976"/>
    <Float64 name="concentratorRadius" valueReference="4" description="Concentrator sphere radius R_1" causality="parameter" variability="fixed" initial="exact" unit="m" min="5E-324" start="1500"/>
    <Float64 name="antennaRadius" valueReference="5" description="Antenna disc radius R_B" causality="parameter" variability="fixed" initial="exact" unit="m" min="5E-324" start="500"/>
    <Float64 name="concentratorMass" valueReference="6" description="Concentrator mass M_1 (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5E-324" start="3.53E6"/>
    <!-- concentratorInertia[3] -->
    <Float64 name="concentratorInertia" valueReference="7" description="Concentrator principal inertia I_xx/yy/zz in frame 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="5E-324" start="1.68E13 1.96E13 1.68E13">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="pvMass" valueReference="10" description="PV array mass M_2 (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5E-324" start="2.01E6"/>
    <!-- pvInertia[3] -->
    <Float64 name="pvInertia" valueReference="11" description="PV array principal inertia I_xx/yy/zz in frame 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="5E-324" start="8.61E6 27300 8.61E6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="pvOffset" valueReference="14" description="Offset d2 of the PV centre of mass along -Z_2" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="orbitRate" valueReference="15" description="Orbit (= Earth rotation) rate omega_E" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/h" min="5E-324" start="7.27220521664304E-5"/>
    <Float64 name="obliquity" valueReference="16" description="Obliquity of the ecliptic epsilon" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0" max="1.5707963267948963" start="0.40898882138400455"/>
    <Float64 name="mu" valueReference="17" description="Gravitational parameter mu of the Earth" causality="parameter" variability="fixed" initial="exact" unit="m3/s2" min="5E-324" start="3.986004418E14"/>
    <Enumeration name="gravityModel" valueReference="18" description="Gravity model (SPEC 5): 1 uniform (uniform field, no gravity-gradient torque (the paper&apos;s case)), 2 gradient (point-mass gravity and gravity-gradient torque)" declaredType="GravityModel" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Enumeration name="allocator" valueReference="19" description="Tension allocator (SPEC 6, issue 14): 1 exact (exact 2-D null-space QP, minimum variance), 2 clarabel (Clarabel interior-point QP, the reference solver of exact), 3 min-norm (minimum 2-norm sum F_j^2 (exact 2-D QP)), 4 centroid (area centroid of the feasible polygon (exact)), 5 chebyshev (Chebyshev centre of the feasible polygon (exact LP)), 6 four-norm (sum (F_j - F*)^4 about the target (2-D Newton, 1e-12)), 7 rate-limited (minimum variance with |dF_j| &lt;= delta1 dt/360 s per step (exact))" declaredType="Allocator" causality="parameter" variability="fixed" initial="exact" min="1" max="7" start="1"/>
    <Enumeration name="conditionStatus" valueReference="20" description="FMI status of a call that meets a condition (tension problem infeasible, capacity margin below marginWarningForce; the outputs tensionFeasible, tensionResidual and intervalMinCapacityMargin show it whatever the status): 1 ok (return OK; the message goes to logConditions (logging on)), 2 warning (return Warning; the message goes to logStatusWarning), 3 error (return Error; the instance goes to the error state)" declaredType="ConditionStatus" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Float64 name="tensionTarget" valueReference="21" description="Target tension F* (Eq. 29)" causality="parameter" variability="tunable" initial="exact" unit="N" min="5E-324" start="200"/>
    <Float64 name="tensionMin" valueReference="22" description="Minimum tension F_min (pretension, Eq. 28)" causality="parameter" variability="tunable" initial="exact" unit="N" min="5E-324" start="1"/>
    <Float64 name="tensionMax" valueReference="23" description="Maximum tension F_max (Eq. 28)" causality="parameter" variability="tunable" initial="exact" unit="N" min="5E-324" start="1E3"/>
    <Float64 name="delta1" valueReference="24" description="Bound delta1 on the tension step (Eq. 32)" causality="parameter" variability="tunable" initial="exact" unit="N" min="5E-324" start="2"/>
    <Float64 name="delta2" valueReference="25" description="Bound delta2 on the tension second difference (Eq. 32)" causality="parameter" variability="tunable" initial="exact" unit="N" min="5E-324" start="2"/>
    <Float64 name="timeOrigin" valueReference="26" description="Time t_0 at which X_b and X_1 lie on the equinox line; the attitude law is evaluated at t - t_0 (SPEC 1)" causality="parameter" variability="fixed" initial="exact" unit="s" displayUnit="h" start="0"/>
    <Float64 name="cableStiffness" valueReference="27" description="Axial stiffness EA of each cable for the unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T - T_ref))); the default (largest double) is a rigid cable (SPEC 12)" causality="parameter" variability="fixed" initial="exact" unit="N" min="5E-324" start="1.7976931348623157E308"/>
    <Float64 name="thermalExpansion" valueReference="28" description="Thermal expansion coefficient alpha_T of each cable (negative for aramid, UHMWPE, carbon fibre); |alpha_T| &lt; 1e-3 1/K and T, T_ref &lt;= 1000 K keep 1 + alpha_T (T - T_ref) &gt; 0; 0 = no thermal strain (SPEC 12)" causality="parameter" variability="fixed" initial="exact" unit="1/K" min="-9.999999999999998E-4" max="9.999999999999998E-4" start="0"/>
    <Float64 name="referenceTemperature" valueReference="29" description="Reference temperature T_ref at which the unstretched lengths are measured (20 degC, the usual metrology reference; SPEC 12)" causality="parameter" variability="fixed" initial="exact" unit="K" min="5E-324" max="1E3" start="293.15"/>
    <Float64 name="marginWarningForce" valueReference="30" description="Disturbance force (any direction) the design must carry: when &gt; 0, each pass of intervalMinCapacityMargin below it is reported once, with the status conditionStatus chooses (0, the default: never)" causality="parameter" variability="tunable" initial="exact" unit="N" min="0" start="0"/>
    <!-- externalForce[3] -->
    <Float64 name="externalForce" valueReference="100" description="External force on concentrator + PV, X_b/Y_b/Z_b component" causality="input" variability="continuous" unit="N" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <!-- externalTorque[3] -->
    <Float64 name="externalTorque" valueReference="103" description="External torque about O_b, X_b/Y_b/Z_b component" causality="input" variability="continuous" unit="N.m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <!-- cableTemperature[8] -->
    <Float64 name="cableTemperature" valueReference="106" description="Temperature T_j of cable j for its thermal strain alpha_T (T_j - T_ref) (SPEC 12)" causality="input" variability="continuous" unit="K" min="5E-324" max="1E3" start="293.15 293.15 293.15 293.15 293.15 293.15 293.15 293.15">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="concentrator.alpha" valueReference="200" description="Concentrator x-y-z Euler angle alpha relative to the body frame b" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="concentrator.beta" valueReference="201" description="Concentrator x-y-z Euler angle beta relative to the body frame b" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="concentrator.gamma" valueReference="202" description="Concentrator x-y-z Euler angle gamma relative to the body frame b" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="concentrator.alphaRate" valueReference="203" description="Time derivative of alpha" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/h"/>
    <Float64 name="concentrator.betaRate" valueReference="204" description="Time derivative of beta" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/h"/>
    <Float64 name="concentrator.gammaRate" valueReference="205" description="Time derivative of gamma" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/h"/>
    <Float64 name="concentrator.alphaAcc" valueReference="206" description="Second time derivative of alpha" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/h2"/>
    <Float64 name="concentrator.betaAcc" valueReference="207" description="Second time derivative of beta" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/h2"/>
    <Float64 name="concentrator.gammaAcc" valueReference="208" description="Second time derivative of gamma" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/h2"/>
    <Float64 name="pv.alpha" valueReference="210" description="PV array z-x-y Euler angle alpha relative to the body frame b" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pv.beta" valueReference="211" description="PV array z-x-y Euler angle beta relative to the body frame b" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pv.gamma" valueReference="212" description="PV array z-x-y Euler angle gamma relative to the body frame b" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pv.alphaRate" valueReference="213" description="Time derivative of alpha" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/h"/>
    <Float64 name="pv.betaRate" valueReference="214" description="Time derivative of beta" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/h"/>
    <Float64 name="pv.gammaRate" valueReference="215" description="Time derivative of gamma" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/h"/>
    <Float64 name="pv.alphaAcc" valueReference="216" description="Second time derivative of alpha" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/h2"/>
    <Float64 name="pv.betaAcc" valueReference="217" description="Second time derivative of beta" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/h2"/>
    <Float64 name="pv.gammaAcc" valueReference="218" description="Second time derivative of gamma" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/h2"/>
    <!-- cable.length[8] -->
    <Float64 name="cable.length" valueReference="300" description="Length L_j of cable j (Eq. 17)" causality="output" variability="continuous" initial="calculated" unit="m" min="0">
      <Dimension start="8"/>
    </Float64>
    <!-- cable.lengthRate[8] -->
    <Float64 name="cable.lengthRate" valueReference="301" description="Length rate of cable j (Eq. 23 corrected)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="m/h">
      <Dimension start="8"/>
    </Float64>
    <!-- cable.tension[8] -->
    <Float64 name="cable.tension" valueReference="302" description="Tension F_j of cable j (Eq. 29)" causality="output" variability="continuous" initial="calculated" unit="N" min="0">
      <Dimension start="8"/>
    </Float64>
    <!-- cable.unstretchedLength[8] -->
    <Float64 name="cable.unstretchedLength" valueReference="303" description="Unstretched length L0 = L/((1 + F/EA)(1 + alpha_T (T_j - T_ref))) winch j must pay out (SPEC 12)" causality="output" variability="continuous" initial="calculated" unit="m" min="0">
      <Dimension start="8"/>
    </Float64>
    <!-- cable.unstretchedLengthRate[8] -->
    <Float64 name="cable.unstretchedLengthRate" valueReference="304" description="Rate of L0 of cable j: analytic dL/dt, backward differences of F and T between communication points (SPEC 12)" causality="output" variability="continuous" initial="calculated" unit="m/s" displayUnit="m/h">
      <Dimension start="8"/>
    </Float64>
    <!-- cable.winchPower[8] -->
    <Float64 name="cable.winchPower" valueReference="305" description="Mechanical power P = -F dL/dt of winch j: positive when it reels in against the tension (SPEC 12)" causality="output" variability="continuous" initial="calculated" unit="W">
      <Dimension start="8"/>
    </Float64>
    <!-- wrench.force[3] -->
    <Float64 name="wrench.force" valueReference="400" description="Force the cables must supply, X_b/Y_b/Z_b (external input subtracted)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <!-- wrench.torque[3] -->
    <Float64 name="wrench.torque" valueReference="403" description="Torque about O_b the cables must supply, X_b/Y_b/Z_b" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="tensionFeasible" valueReference="410" description="A tension within the bounds supplies the required wrench" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tensionResidual" valueReference="411" description="Equality residual |J_b F - W|" causality="output" variability="continuous" initial="calculated" unit="N" min="0"/>
    <Float64 name="maxTensionStep" valueReference="412" description="Running max |F_j(t+dt) - F_j(t)| over communication points (Eq. 30)" causality="output" variability="discrete" initial="calculated" unit="N" min="0"/>
    <Float64 name="maxTensionSecondDifference" valueReference="413" description="Running max |F_j(t+dt) - 2F_j(t) + F_j(t-dt)| (Eq. 31)" causality="output" variability="discrete" initial="calculated" unit="N" min="0"/>
    <Boolean name="tensionContinuous" valueReference="414" description="Eq. 32 holds so far (steps &lt;= delta1, second differences &lt;= delta2)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reservedCableLength" valueReference="415" description="Running sum over cables of max_t L_j (Eq. 33)" causality="output" variability="discrete" initial="calculated" unit="m" min="0"/>
    <Float64 name="winchPower" valueReference="416" description="Total winch power sum_j P_j, P_j = -F_j dL_j/dt (positive: the winches do work on the cables; 0 to round-off when W = 0)" causality="output" variability="continuous" initial="calculated" unit="W"/>
    <Float64 name="winchPowerDrawn" valueReference="417" description="Power drawn by winch motors without regeneration, sum_j max(P_j, 0)" causality="output" variability="continuous" initial="calculated" unit="W" min="0"/>
    <Float64 name="winchEnergy" valueReference="418" description="Running signed winch energy, integral of sum_j P_j dt since the start (trapezoid rule over communication points)" causality="output" variability="discrete" initial="calculated" unit="J"/>
    <Float64 name="winchEnergyDrawn" valueReference="419" description="Running drawn winch energy, integral of sum_j max(P_j, 0) dt since the start (trapezoid rule over communication points)" causality="output" variability="discrete" initial="calculated" unit="J" min="0"/>
    <Float64 name="capacityMargin" valueReference="420" description="SPEC 11 capacity margin of the required wrench in the norm |(F, T/R_1)|: distance to the boundary of the available wrench set, negative outside" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="solarPressureMargin" valueReference="421" description="Largest additional external force along -s (away from the paper&apos;s Sun, SPEC 10) the cables carry" causality="output" variability="continuous" initial="calculated" unit="N" min="0"/>
    <!-- axisMarginPositive[3] -->
    <Float64 name="axisMarginPositive" valueReference="422" description="Largest additional external force along +X_b/Y_b/Z_b the cables carry" causality="output" variability="continuous" initial="calculated" unit="N" min="0">
      <Dimension start="3"/>
    </Float64>
    <!-- axisMarginNegative[3] -->
    <Float64 name="axisMarginNegative" valueReference="425" description="Largest additional external force along -X_b/Y_b/Z_b the cables carry" causality="output" variability="continuous" initial="calculated" unit="N" min="0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="minCapacityMargin" valueReference="430" description="Running min of capacityMargin over communication points" causality="output" variability="discrete" initial="calculated" unit="N"/>
    <Float64 name="minSolarPressureMargin" valueReference="431" description="Running min of solarPressureMargin: largest constant Sun-following force carried at every communication point so far" causality="output" variability="discrete" initial="calculated" unit="N" min="0"/>
    <!-- minAxisMarginPositive[3] -->
    <Float64 name="minAxisMarginPositive" valueReference="432" description="Running min of axisMarginPositive: largest constant force along +X_b/Y_b/Z_b carried so far" causality="output" variability="discrete" initial="calculated" unit="N" min="0">
      <Dimension start="3"/>
    </Float64>
    <!-- minAxisMarginNegative[3] -->
    <Float64 name="minAxisMarginNegative" valueReference="435" description="Running min of axisMarginNegative: largest constant force along -X_b/Y_b/Z_b carried so far" causality="output" variability="discrete" initial="calculated" unit="N" min="0">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="rateLimitHeld" valueReference="438" description="Rate-limited allocator: |F_j(t) - F_j(t_prev)| &lt;= delta1 dt/360 s held at this step (always true for the other allocators)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="intervalMinCapacityMargin" valueReference="440" description="Continuous-time minimum of capacityMargin over the last communication interval (refined between the points to 1e-4 N or 1 ms, inputs held; a pass below marginWarningForce is reported once, with the status conditionStatus chooses)" causality="output" variability="discrete" initial="calculated" unit="N"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="300" dependencies=""/>
    <Output valueReference="301" dependencies=""/>
    <Output valueReference="302" dependencies="100 103"/>
    <Output valueReference="303" dependencies="100 103 106"/>
    <Output valueReference="304" dependencies="100 103 106"/>
    <Output valueReference="305" dependencies="100 103"/>
    <Output valueReference="400" dependencies="100 103"/>
    <Output valueReference="403" dependencies="100 103"/>
    <Output valueReference="410" dependencies="100 103"/>
    <Output valueReference="411" dependencies="100 103"/>
    <Output valueReference="412" dependencies="100 103"/>
    <Output valueReference="413" dependencies="100 103"/>
    <Output valueReference="414" dependencies="100 103"/>
    <Output valueReference="415" dependencies=""/>
    <Output valueReference="416" dependencies="100 103"/>
    <Output valueReference="417" dependencies="100 103"/>
    <Output valueReference="418" dependencies="100 103"/>
    <Output valueReference="419" dependencies="100 103"/>
    <Output valueReference="420" dependencies="100 103"/>
    <Output valueReference="421" dependencies="100 103"/>
    <Output valueReference="422" dependencies="100 103"/>
    <Output valueReference="425" dependencies="100 103"/>
    <Output valueReference="430" dependencies="100 103"/>
    <Output valueReference="431" dependencies="100 103"/>
    <Output valueReference="432" dependencies="100 103"/>
    <Output valueReference="435" dependencies="100 103"/>
    <Output valueReference="438" dependencies="100 103"/>
    <Output valueReference="440" dependencies="100 103"/>
    <InitialUnknown valueReference="200" dependencies="15 16 26"/>
    <InitialUnknown valueReference="201" dependencies="15 16 26"/>
    <InitialUnknown valueReference="202" dependencies="15 16 26"/>
    <InitialUnknown valueReference="203" dependencies="15 16 26"/>
    <InitialUnknown valueReference="204" dependencies="15 16 26"/>
    <InitialUnknown valueReference="205" dependencies="15 16 26"/>
    <InitialUnknown valueReference="206" dependencies="15 16 26"/>
    <InitialUnknown valueReference="207" dependencies="15 16 26"/>
    <InitialUnknown valueReference="208" dependencies="15 16 26"/>
    <InitialUnknown valueReference="210" dependencies="15 16 26"/>
    <InitialUnknown valueReference="211" dependencies="15 16 26"/>
    <InitialUnknown valueReference="212" dependencies="15 16 26"/>
    <InitialUnknown valueReference="213" dependencies="15 16 26"/>
    <InitialUnknown valueReference="214" dependencies="15 16 26"/>
    <InitialUnknown valueReference="215" dependencies="15 16 26"/>
    <InitialUnknown valueReference="216" dependencies="15 16 26"/>
    <InitialUnknown valueReference="217" dependencies="15 16 26"/>
    <InitialUnknown valueReference="218" dependencies="15 16 26"/>
    <InitialUnknown valueReference="300" dependencies="1 2 3 4 5 15 16 26"/>
    <InitialUnknown valueReference="301" dependencies="1 2 3 4 5 15 16 26"/>
    <InitialUnknown valueReference="302" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="303" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 27 28 29 100 103 106"/>
    <InitialUnknown valueReference="304" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 27 28 29 100 103 106"/>
    <InitialUnknown valueReference="305" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="400" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="403" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="410" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="411" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="412" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="413" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="414" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="415" dependencies="1 2 3 4 5 15 16 26"/>
    <InitialUnknown valueReference="416" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="417" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="418" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="419" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="420" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="421" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="422" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="425" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="430" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="431" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="432" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="435" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="438" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
    <InitialUnknown valueReference="440" dependencies="1 2 3 4 5 6 7 10 11 14 15 16 17 18 19 21 22 23 24 25 26 100 103"/>
  </ModelStructure>
</fmiModelDescription>
