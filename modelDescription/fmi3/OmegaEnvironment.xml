<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OmegaEnvironment" instantiationToken="{954edf32-9d1a-8d06-a113-12d3d40177a6}" description="SSPS-OMEGA environment at GEO: Sun direction, Earth&apos;s shadow and the solar-radiation-pressure wrench on the concentrator + PV (SPEC.md 10)" author="omega-cable contributors" version="0.1.0" copyright="omega-cable contributors" license="MIT OR Apache-2.0" generationTool="omega-cable 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="OmegaEnvironment" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
  <TypeDefinitions>
    <EnumerationType name="ShadowModel">
      <Item name="cylindrical" value="1" description="cylinder of radius R_E, factor 0 or 1"/>
      <Item name="conical" value="2" description="umbra and penumbra (Montenbruck &amp; Gill 3.4.2)"/>
    </EnumerationType>
    <EnumerationType name="ReactionMode">
      <Item name="free-flying" value="1" description="free-flying station: W_ext = F_a - (m_a/m)(F_a + F_antenna)"/>
      <Item name="antenna-station-keeping" value="2" description="antenna held by its own station keeping: W_ext = F_a"/>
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
    <Float64 name="orbitRate" valueReference="15" description="Orbit (= Earth rotation) rate omega_E" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/h" min="5E-324" start="7.27220521664304E-5"/>
    <Float64 name="obliquity" valueReference="16" description="Obliquity of the ecliptic epsilon" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0" max="1.5707963267948963" start="0.40898882138400455"/>
    <Float64 name="timeOrigin" valueReference="26" description="Time t_0 at which X_b and X_1 lie on the equinox line; the attitude law is evaluated at t - t_0 (SPEC 1)" causality="parameter" variability="fixed" initial="exact" unit="s" displayUnit="h" start="0"/>
    <Float64 name="mu" valueReference="17" description="Gravitational parameter mu of the Earth" causality="parameter" variability="fixed" initial="exact" unit="m3/s2" min="5E-324" start="3.986004418E14"/>
    <Float64 name="concentratorMass" valueReference="6" description="Concentrator mass M_1 (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5E-324" start="3.53E6"/>
    <Float64 name="pvMass" valueReference="10" description="PV array mass M_2 (Table 1)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5E-324" start="2.01E6"/>
    <Float64 name="sunLongitudeEpoch" valueReference="40" description="Mean ecliptic longitude of the Sun lambda_s0 at t = t_0; 90 deg = June solstice = the paper&apos;s Sun (SPEC 10); day of year d gives 90 deg + 360 deg (d - 172)/365.2422" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    <Boolean name="annualMotion" valueReference="41" description="The Sun advances along the ecliptic at n_s = 2 pi/(365.2422 d); false freezes it at lambda_s0 (the paper&apos;s fixed Sun)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="shadowModel" valueReference="42" description="Earth shadow model (SPEC 10): 1 cylindrical (cylinder of radius R_E, factor 0 or 1), 2 conical (umbra and penumbra (Montenbruck &amp; Gill 3.4.2))" declaredType="ShadowModel" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="earthRadius" valueReference="43" description="Earth radius R_E of the shadow, WGS-84 equatorial (SPEC 10); must be below the orbit radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="5E-324" start="6378137"/>
    <Float64 name="solarPressure" valueReference="44" description="Solar radiation pressure P at 1 AU, flux / c (SPEC 10; Montenbruck &amp; Gill 3.4)" causality="parameter" variability="fixed" initial="exact" unit="N/m2" min="0" start="4.56E-6"/>
    <Float64 name="concentratorArea" valueReference="45" description="Projected area of the concentrator orb, pi R_1^2 with R_1 = 1500 m (SPEC 9, 10)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="7068583.470577034"/>
    <Float64 name="concentratorAbsorbed" valueReference="46" description="Absorbed fraction alpha of the concentrator orb; alpha + rho_s + rho_d = 1 (default black, SPEC 10)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Float64 name="concentratorSpecular" valueReference="47" description="Specularly reflected fraction rho_s of the concentrator orb" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="concentratorDiffuse" valueReference="48" description="Diffusely (Lambertian) reflected fraction rho_d of the concentrator orb" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="pvArea" valueReference="49" description="Area of the Sun-pointing PV plate; 0 because it sits inside the orb and shares its light (SPEC 10)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="0"/>
    <Float64 name="pvAbsorbed" valueReference="50" description="Absorbed fraction alpha of the PV plate; alpha + rho_s + rho_d = 1 (default black, SPEC 10)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Float64 name="pvSpecular" valueReference="51" description="Specularly reflected fraction rho_s of the PV plate" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="pvDiffuse" valueReference="52" description="Diffusely (Lambertian) reflected fraction rho_d of the PV plate" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="antennaArea" valueReference="53" description="Antenna plate area, pi R_B^2 with R_B = 500 m, normal +-Z_b (SPEC 9, 10)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="785398.1633974483"/>
    <Float64 name="antennaAbsorbed" valueReference="54" description="Absorbed fraction alpha of the antenna plate; alpha + rho_s + rho_d = 1 (default black, SPEC 10)" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Float64 name="antennaSpecular" valueReference="55" description="Specularly reflected fraction rho_s of the antenna plate" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <Float64 name="antennaDiffuse" valueReference="56" description="Diffusely (Lambertian) reflected fraction rho_d of the antenna plate" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0"/>
    <!-- pressureCentre[3] -->
    <Float64 name="pressureCentre" valueReference="57" description="Centre of pressure of the concentrator-PV assembly relative to O_b, body frame (0: orb centred, SPEC 10)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Enumeration name="reactionMode" valueReference="60" description="How the rest of the station reacts to its own solar pressure (SPEC 10): 1 free-flying (free-flying station: W_ext = F_a - (m_a/m)(F_a + F_antenna)), 2 antenna-station-keeping (antenna held by its own station keeping: W_ext = F_a)" declaredType="ReactionMode" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="2"/>
    <Float64 name="antennaMass" valueReference="61" description="Antenna mass for reaction mode 1; 1.0e6 kg is an assumption (not in the paper, SPEC 10)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" start="1E6"/>
    <!-- sunDirection[3] -->
    <Float64 name="sunDirection" valueReference="200" description="Unit vector from the Earth&apos;s centre to the Sun, X_b/Y_b/Z_b component (SPEC 10)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sunLongitude" valueReference="203" description="Ecliptic longitude of the Sun lambda_s(t), wrapped to [0, 2 pi)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg" min="0"/>
    <Boolean name="eclipse" valueReference="204" description="The station is (partly) in the Earth&apos;s shadow: illuminatedFraction &lt; 1" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="illuminatedFraction" valueReference="205" description="Visible fraction nu of the solar disc (0 or 1 for the cylindrical shadow)" causality="output" variability="continuous" initial="calculated" min="0"/>
    <!-- srp.assemblyForce[3] -->
    <Float64 name="srp.assemblyForce" valueReference="206" description="SRP force on the concentrator-PV assembly F_a, X_b/Y_b/Z_b component" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <!-- srp.assemblyTorque[3] -->
    <Float64 name="srp.assemblyTorque" valueReference="209" description="SRP torque on the assembly about O_b T_a, X_b/Y_b/Z_b component" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="3"/>
    </Float64>
    <!-- srp.antennaForce[3] -->
    <Float64 name="srp.antennaForce" valueReference="212" description="SRP force on the antenna plate, X_b/Y_b/Z_b component" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <!-- externalForce[3] -->
    <Float64 name="externalForce" valueReference="215" description="External force W_ext on concentrator + PV for the reaction mode, X_b/Y_b/Z_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <!-- externalTorque[3] -->
    <Float64 name="externalTorque" valueReference="218" description="External torque W_ext about O_b, X_b/Y_b/Z_b component (connects to OmegaCable&apos;s input of the same name)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="3"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <InitialUnknown valueReference="200" dependencies="15 16 26 40 41"/>
    <InitialUnknown valueReference="203" dependencies="15 16 26 40 41"/>
    <InitialUnknown valueReference="204" dependencies="15 16 26 17 40 41 42 43"/>
    <InitialUnknown valueReference="205" dependencies="15 16 26 17 40 41 42 43"/>
    <InitialUnknown valueReference="206" dependencies="15 16 26 17 6 10 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 60 61"/>
    <InitialUnknown valueReference="209" dependencies="15 16 26 17 6 10 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 60 61"/>
    <InitialUnknown valueReference="212" dependencies="15 16 26 17 6 10 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 60 61"/>
    <InitialUnknown valueReference="215" dependencies="15 16 26 17 6 10 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 60 61"/>
    <InitialUnknown valueReference="218" dependencies="15 16 26 17 6 10 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 60 61"/>
  </ModelStructure>
</fmiModelDescription>
