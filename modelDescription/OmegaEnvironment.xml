<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OmegaEnvironment" guid="{219bf8e4-83ec-8c15-893c-4db4bc2066e5}" description="SSPS-OMEGA environment at GEO: Sun direction, Earth&apos;s shadow and the solar-radiation-pressure wrench on the concentrator + PV (SPEC.md 10)" author="omega-cable contributors" version="0.1.0" copyright="omega-cable contributors" license="MIT OR Apache-2.0" generationTool="omega-cable 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="OmegaEnvironment" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="OmegaEnvironment" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="h" factor="2.777777777777778E-4"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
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
    <ScalarVariable name="orbitRate" valueReference="15" description="Orbit (= Earth rotation) rate omega_E" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/h" min="5E-324" start="7.27220521664304E-5"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="obliquity" valueReference="16" description="Obliquity of the ecliptic epsilon" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.5707963267948963" start="0.40898882138400455"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="timeOrigin" valueReference="26" description="Time t_0 at which X_b and X_1 lie on the equinox line; the attitude law is evaluated at t - t_0 (SPEC 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="h" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="mu" valueReference="17" description="Gravitational parameter mu of the Earth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s2" min="5E-324" start="3.986004418E14"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="concentratorMass" valueReference="6" description="Concentrator mass M_1 (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5E-324" start="3.53E6"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="pvMass" valueReference="10" description="PV array mass M_2 (Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5E-324" start="2.01E6"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="sunLongitudeEpoch" valueReference="40" description="Mean ecliptic longitude of the Sun lambda_s0 at t = t_0; 90 deg = June solstice = the paper&apos;s Sun (SPEC 10); day of year d gives 90 deg + 360 deg (d - 172)/365.2422" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="annualMotion" valueReference="41" description="The Sun advances along the ecliptic at n_s = 2 pi/(365.2422 d); false freezes it at lambda_s0 (the paper&apos;s fixed Sun)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="shadowModel" valueReference="42" description="Earth shadow model (SPEC 10): 1 cylindrical (cylinder of radius R_E, factor 0 or 1), 2 conical (umbra and penumbra (Montenbruck &amp; Gill 3.4.2))" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="earthRadius" valueReference="43" description="Earth radius R_E of the shadow, WGS-84 equatorial (SPEC 10); must be below the orbit radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5E-324" start="6378137"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="solarPressure" valueReference="44" description="Solar radiation pressure P at 1 AU, flux / c (SPEC 10; Montenbruck &amp; Gill 3.4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m2" min="0" start="4.56E-6"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="concentratorArea" valueReference="45" description="Projected area of the concentrator orb, pi R_1^2 with R_1 = 1500 m (SPEC 9, 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" start="7068583.470577034"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="concentratorAbsorbed" valueReference="46" description="Absorbed fraction alpha of the concentrator orb; alpha + rho_s + rho_d = 1 (default black, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="concentratorSpecular" valueReference="47" description="Specularly reflected fraction rho_s of the concentrator orb" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="concentratorDiffuse" valueReference="48" description="Diffusely (Lambertian) reflected fraction rho_d of the concentrator orb" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="pvArea" valueReference="49" description="Area of the Sun-pointing PV plate; 0 because it sits inside the orb and shares its light (SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pvAbsorbed" valueReference="50" description="Absorbed fraction alpha of the PV plate; alpha + rho_s + rho_d = 1 (default black, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="pvSpecular" valueReference="51" description="Specularly reflected fraction rho_s of the PV plate" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="pvDiffuse" valueReference="52" description="Diffusely (Lambertian) reflected fraction rho_d of the PV plate" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="antennaArea" valueReference="53" description="Antenna plate area, pi R_B^2 with R_B = 500 m, normal +-Z_b (SPEC 9, 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" start="785398.1633974483"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="antennaAbsorbed" valueReference="54" description="Absorbed fraction alpha of the antenna plate; alpha + rho_s + rho_d = 1 (default black, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="antennaSpecular" valueReference="55" description="Specularly reflected fraction rho_s of the antenna plate" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="antennaDiffuse" valueReference="56" description="Diffusely (Lambertian) reflected fraction rho_d of the antenna plate" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="pressureCentre[1]" valueReference="57" description="Centre of pressure of the concentrator-PV assembly relative to O_b, body frame (0: orb centred, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="pressureCentre[2]" valueReference="58" description="Centre of pressure of the concentrator-PV assembly relative to O_b, body frame (0: orb centred, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="pressureCentre[3]" valueReference="59" description="Centre of pressure of the concentrator-PV assembly relative to O_b, body frame (0: orb centred, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="reactionMode" valueReference="60" description="How the rest of the station reacts to its own solar pressure (SPEC 10): 1 free-flying (free-flying station: W_ext = F_a - (m_a/m)(F_a + F_antenna)), 2 antenna-station-keeping (antenna held by its own station keeping: W_ext = F_a)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="antennaMass" valueReference="61" description="Antenna mass for reaction mode 1; 1.0e6 kg is an assumption (not in the paper, SPEC 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1E6"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="sunDirection[1]" valueReference="200" description="Unit vector from the Earth&apos;s centre to the Sun, X_b component (SPEC 10)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="sunDirection[2]" valueReference="201" description="Unit vector from the Earth&apos;s centre to the Sun, Y_b component (SPEC 10)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="sunDirection[3]" valueReference="202" description="Unit vector from the Earth&apos;s centre to the Sun, Z_b component (SPEC 10)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="sunLongitude" valueReference="203" description="Ecliptic longitude of the Sun lambda_s(t), wrapped to [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="eclipse" valueReference="204" description="The station is (partly) in the Earth&apos;s shadow: illuminatedFraction &lt; 1" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="illuminatedFraction" valueReference="205" description="Visible fraction nu of the solar disc (0 or 1 for the cylindrical shadow)" causality="output" variability="continuous" initial="calculated">
      <Real min="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="srp.assemblyForce[1]" valueReference="206" description="SRP force on the concentrator-PV assembly F_a, X_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="srp.assemblyForce[2]" valueReference="207" description="SRP force on the concentrator-PV assembly F_a, Y_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="srp.assemblyForce[3]" valueReference="208" description="SRP force on the concentrator-PV assembly F_a, Z_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="srp.assemblyTorque[1]" valueReference="209" description="SRP torque on the assembly about O_b T_a, X_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="srp.assemblyTorque[2]" valueReference="210" description="SRP torque on the assembly about O_b T_a, Y_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="srp.assemblyTorque[3]" valueReference="211" description="SRP torque on the assembly about O_b T_a, Z_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="srp.antennaForce[1]" valueReference="212" description="SRP force on the antenna plate, X_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="srp.antennaForce[2]" valueReference="213" description="SRP force on the antenna plate, Y_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="srp.antennaForce[3]" valueReference="214" description="SRP force on the antenna plate, Z_b component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="externalForce[1]" valueReference="215" description="External force W_ext on concentrator + PV for the reaction mode, X_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="externalForce[2]" valueReference="216" description="External force W_ext on concentrator + PV for the reaction mode, Y_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="externalForce[3]" valueReference="217" description="External force W_ext on concentrator + PV for the reaction mode, Z_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="externalTorque[1]" valueReference="218" description="External torque W_ext about O_b, X_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="externalTorque[2]" valueReference="219" description="External torque W_ext about O_b, Y_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="externalTorque[3]" valueReference="220" description="External torque W_ext about O_b, Z_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="30" dependencies="2 3 4 8 9"/>
      <Unknown index="31" dependencies="2 3 4 8 9"/>
      <Unknown index="32" dependencies="2 3 4 8 9"/>
      <Unknown index="33" dependencies="2 3 4 8 9"/>
      <Unknown index="34" dependencies="2 3 4 5 8 9 10 11"/>
      <Unknown index="35" dependencies="2 3 4 5 8 9 10 11"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
