<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HelicalGearWear" description="Dynamic wear evolution of a helical gear pair (LTCA + 8-DOF dynamics + Archard wear) after Yuan et al. (2025)" generationTool="gearwear 0.1.0" version="0.1.0" license="MIT" instantiationToken="{df34c50e-1cb9-1226-32ca-5711f5f541c4}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HelicalGearWear" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="1/Pa">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/um" factor="1e-6"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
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
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="m2/N">
      <BaseUnit kg="-1" m="1" s="2"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
      <DisplayUnit name="mm2/s" factor="1000000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="mode changes, surface updates and other events"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logStatusError" description="errors: illegal calls, invalid arguments, failed steps"/>
    <Category name="logCalls" description="every FMI function call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="normal_module" valueReference="1" description="normal module m_n" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0001" max="0.1" start="0.005"/>
    <Float64 name="transverse_pressure_angle" valueReference="2" description="transverse pressure angle alpha_t at the reference circle" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="0.17453292519943295" max="0.6108652381980153" start="0.3490658503988659"/>
    <Float64 name="helix_angle" valueReference="3" description="reference helix angle beta (0 = spur; &gt; 0 right hand, &lt; 0 left hand: mirrors the face coordinate and the axial force)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-0.7836528341454538" max="0.7836528341454538" start="0.2617993877991494"/>
    <Float64 name="face_width" valueReference="4" description="face width b" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.001" max="2" start="0.07100000000000001"/>
    <Float64 name="centre_distance" valueReference="5" description="working centre distance (0 = zero-backlash value from the profile shifts)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="20" start="0"/>
    <Float64 name="addendum_coefficient" valueReference="6" description="addendum coefficient h_a*" causality="parameter" variability="fixed" min="0.5" max="1.5" start="1"/>
    <Float64 name="bottom_clearance_coefficient" valueReference="7" description="bottom clearance coefficient c*" causality="parameter" variability="fixed" min="0.1" max="0.5" start="0.25"/>
    <Float64 name="young_modulus" valueReference="8" description="Young&apos;s modulus of both gears" causality="parameter" variability="fixed" unit="Pa" displayUnit="GPa" min="1e9" max="1e12" start="2.1e11"/>
    <Float64 name="poisson_ratio" valueReference="9" description="Poisson&apos;s ratio of both gears" causality="parameter" variability="fixed" min="0" max="0.49" start="0.3"/>
    <Float64 name="density" valueReference="10" description="density of the gear blanks" causality="parameter" variability="fixed" unit="kg/m3" min="100" max="30000" start="7850"/>
    <Float64 name="input_torque" valueReference="11" description="input (pinion) torque (&lt; 0: reversed torque, the coast flanks carry the load; its absolute value (&gt;= 1e-3 at initialization) sets the LTCA load range)" causality="input" variability="continuous" unit="N.m" min="-1e7" max="1e7" start="3200"/>
    <Float64 name="input_speed" valueReference="12" description="input (pinion) speed" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" min="0.001" max="5000" start="104.71975511965977"/>
    <Float64 name="installation_angle" valueReference="13" description="installation angle psi (Eq. 6)" causality="parameter" variability="fixed" unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="mesh_damping_ratio" valueReference="14" description="mesh damping ratio zeta: c_m = 2 zeta sqrt(k_m m_e)" causality="parameter" variability="tunable" min="0" max="0.5" start="0.07"/>
    <Float64 name="support_damping_ratio" valueReference="15" description="support damping ratio per direction: c = 2 zeta sqrt(k m)" causality="parameter" variability="tunable" min="0" max="0.5" start="0.02"/>
    <Float64 name="slice_coupling_length" valueReference="16" description="decay length of the Pasternak coupling between slices (0 = automatic: FE-calibrated plate-strip coupling, shear + bending with the helical face-end compliance, fitted in the whole depth, tooth thickness and helix angle, docs/calibration.md)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="1" start="0"/>
    <Float64 name="lubricant.pressure_viscosity" valueReference="17" description="pressure-viscosity coefficient alpha_0 (Eq. 15) at lubricant.reference_temperature" causality="parameter" variability="fixed" unit="1/Pa" min="1e-10" max="1e-6" start="1.2e-8"/>
    <Float64 name="lubricant.dynamic_viscosity" valueReference="18" description="dynamic viscosity eta_0 (Eq. 15) at lubricant.reference_temperature (0 = from the viscosity line of lubricant.viscosity_grade or _40/_100 alone)" causality="parameter" variability="fixed" unit="Pa.s" min="0" max="10" start="0.0065"/>
    <Float64 name="wear.boundary_coefficient" valueReference="19" description="boundary-lubrication wear coefficient k_0 (Eq. 13)" causality="parameter" variability="tunable" unit="m2/N" min="0" max="1e-12" start="5.4e-18"/>
    <Float64 name="wear.acceleration" valueReference="20" description="physical pinion revolutions represented by one simulated revolution" causality="parameter" variability="tunable" min="1" max="1e9" start="1"/>
    <Float64 name="wear.update_threshold" valueReference="21" description="wear depth between tooth-surface updates (Eq. 16)" causality="parameter" variability="tunable" unit="m" displayUnit="um" min="1e-9" max="0.0001" start="1e-6"/>
    <Int32 name="wear.enabled" valueReference="22" description="wear accumulation on (1) or off (0)" causality="parameter" variability="tunable" min="0" max="1" start="1"/>
    <UInt64 name="n_profile" valueReference="23" description="flank grid points along the profile" causality="structuralParameter" variability="fixed" min="4" max="200" start="30"/>
    <UInt64 name="n_face" valueReference="24" description="slices across the face width (LTCA slices and flank grid columns)" causality="structuralParameter" variability="fixed" min="2" max="200" start="24"/>
    <Int32 name="mesh_positions" valueReference="25" description="LTCA engagement positions per mesh cycle" causality="parameter" variability="fixed" min="4" max="512" start="96"/>
    <Int32 name="steps_per_mesh" valueReference="26" description="Newmark steps per mesh period" causality="parameter" variability="fixed" min="8" max="1024" start="32"/>
    <Int32 name="load_levels" valueReference="27" description="load levels of the LTCA tables" causality="parameter" variability="fixed" min="2" max="64" start="16"/>
    <Float64 name="load_max_factor" valueReference="28" description="highest tabulated mesh force / nominal static mesh force" causality="parameter" variability="fixed" min="1" max="20" start="3"/>
    <Int32 name="pinion.teeth" valueReference="29" description="number of teeth" causality="parameter" variability="fixed" min="6" max="400" start="37"/>
    <Float64 name="pinion.profile_shift" valueReference="30" description="profile shift coefficient x (ISO 21771)" causality="parameter" variability="fixed" min="-1.5" max="1.5" start="0"/>
    <Float64 name="pinion.tip_diameter" valueReference="31" description="tip diameter (0 = ISO 21771 with tip alteration)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="10" start="0"/>
    <Float64 name="pinion.bore_diameter" valueReference="32" description="bore (rim inner) diameter for the fillet-foundation term (0 = half the root diameter)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="10" start="0"/>
    <Float64 name="pinion.roughness_rq" valueReference="33" description="RMS surface roughness Rq (Eq. 14)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="1e-9" max="1e-5" start="3e-7"/>
    <Float64 name="pinion.tip_relief_amount" valueReference="34" description="tip relief amount at the tip" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.0005" start="0"/>
    <Float64 name="pinion.tip_relief_length" valueReference="35" description="tip relief roll length from the tip along the line of action" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="0.5" start="0"/>
    <Float64 name="pinion.tip_relief_exponent" valueReference="36" description="tip relief curve exponent (1 linear, 2 parabolic)" causality="parameter" variability="fixed" min="1" max="4" start="2"/>
    <Float64 name="pinion.lead_crown" valueReference="37" description="lead crown amount at the face ends (parabolic)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.0005" start="0"/>
    <Float64 name="pinion.bias_amount" valueReference="38" description="bias modification amount at the mesh-in/mesh-out corners (parabolic along the contact-line normal)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.0005" start="0"/>
    <Float64 name="pinion.mass" valueReference="39" description="mass (0 = steel disc of reference diameter x face width)" causality="parameter" variability="fixed" unit="kg" min="0" max="100000" start="0"/>
    <Float64 name="pinion.inertia" valueReference="40" description="polar moment of inertia (0 = disc m r^2/2)" causality="parameter" variability="fixed" unit="kg.m2" min="0" max="100000" start="0"/>
    <Float64 name="pinion.support_stiffness_x" valueReference="41" description="support stiffness along x" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1e13" start="1e11"/>
    <Float64 name="pinion.support_stiffness_y" valueReference="42" description="support stiffness along y" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1e13" start="1e11"/>
    <Float64 name="pinion.support_stiffness_z" valueReference="43" description="support stiffness along z (axial)" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1e13" start="1e8"/>
    <Int32 name="wheel.teeth" valueReference="44" description="number of teeth" causality="parameter" variability="fixed" min="6" max="400" start="106"/>
    <Float64 name="wheel.profile_shift" valueReference="45" description="profile shift coefficient x (ISO 21771)" causality="parameter" variability="fixed" min="-1.5" max="1.5" start="0"/>
    <Float64 name="wheel.tip_diameter" valueReference="46" description="tip diameter (0 = ISO 21771 with tip alteration)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="10" start="0"/>
    <Float64 name="wheel.bore_diameter" valueReference="47" description="bore (rim inner) diameter for the fillet-foundation term (0 = half the root diameter)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="10" start="0"/>
    <Float64 name="wheel.roughness_rq" valueReference="48" description="RMS surface roughness Rq (Eq. 14)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="1e-9" max="1e-5" start="3e-7"/>
    <Float64 name="wheel.tip_relief_amount" valueReference="49" description="tip relief amount at the tip" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.0005" start="0"/>
    <Float64 name="wheel.tip_relief_length" valueReference="50" description="tip relief roll length from the tip along the line of action" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="0.5" start="0"/>
    <Float64 name="wheel.tip_relief_exponent" valueReference="51" description="tip relief curve exponent (1 linear, 2 parabolic)" causality="parameter" variability="fixed" min="1" max="4" start="2"/>
    <Float64 name="wheel.lead_crown" valueReference="52" description="lead crown amount at the face ends (parabolic)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.0005" start="0"/>
    <Float64 name="wheel.bias_amount" valueReference="53" description="bias modification amount at the mesh-in/mesh-out corners (parabolic along the contact-line normal)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.0005" start="0"/>
    <Float64 name="wheel.mass" valueReference="54" description="mass (0 = steel disc of reference diameter x face width)" causality="parameter" variability="fixed" unit="kg" min="0" max="100000" start="0"/>
    <Float64 name="wheel.inertia" valueReference="55" description="polar moment of inertia (0 = disc m r^2/2)" causality="parameter" variability="fixed" unit="kg.m2" min="0" max="100000" start="0"/>
    <Float64 name="wheel.support_stiffness_x" valueReference="56" description="support stiffness along x" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1e13" start="1e10"/>
    <Float64 name="wheel.support_stiffness_y" valueReference="57" description="support stiffness along y" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1e13" start="1e10"/>
    <Float64 name="wheel.support_stiffness_z" valueReference="58" description="support stiffness along z (axial)" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1e13" start="1e8"/>
    <Float64 name="pinion.tip_edge_radius" valueReference="59" description="tip edge rounding radius (transverse arc tangent to involute and tip circle; 0 = sharp edge, no contact off the line of action)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="0.01" start="0.0005"/>
    <Float64 name="pinion.face_edge_chamfer" valueReference="60" description="45 deg chamfer width at both face ends (0 = sharp face ends)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="0.01" start="0"/>
    <Float64 name="wheel.tip_edge_radius" valueReference="61" description="tip edge rounding radius (transverse arc tangent to involute and tip circle; 0 = sharp edge, no contact off the line of action)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="0.01" start="0.0005"/>
    <Float64 name="wheel.face_edge_chamfer" valueReference="62" description="45 deg chamfer width at both face ends (0 = sharp face ends)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0" max="0.01" start="0"/>
    <Float64 name="backlash" valueReference="63" description="normal backlash along the line of action (0 = automatic: ISO/TR 10064-2 minimum for industrial drives, (2/3)(0.06 mm + 0.0005 a + 0.03 m_n), as a tooth thickness allowance per ISO 21771)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    <Float64 name="pinion.coast_tip_relief_amount" valueReference="74" description="coast-flank tip relief amount (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-1" max="0.0005" start="-1"/>
    <Float64 name="pinion.coast_tip_relief_length" valueReference="75" description="coast-flank tip relief roll length (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1" max="0.5" start="-1"/>
    <Float64 name="pinion.coast_lead_crown" valueReference="76" description="coast-flank lead crown (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-1" max="0.0005" start="-1"/>
    <Float64 name="pinion.coast_bias_amount" valueReference="77" description="coast-flank bias modification (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-1" max="0.0005" start="-1"/>
    <Float64 name="wheel.coast_tip_relief_amount" valueReference="78" description="coast-flank tip relief amount (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-1" max="0.0005" start="-1"/>
    <Float64 name="wheel.coast_tip_relief_length" valueReference="79" description="coast-flank tip relief roll length (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1" max="0.5" start="-1"/>
    <Float64 name="wheel.coast_lead_crown" valueReference="80" description="coast-flank lead crown (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-1" max="0.0005" start="-1"/>
    <Float64 name="wheel.coast_bias_amount" valueReference="81" description="coast-flank bias modification (-1 = as the drive flank)" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-1" max="0.0005" start="-1"/>
    <Float64 name="mesh_misalignment" valueReference="82" description="mesh misalignment f_ma (ISO 6336-1): linear separation of the flanks across the face in the plane of action; &gt; 0 opens the clearance toward z = b" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-0.0005" max="0.0005" start="0"/>
    <Float64 name="pinion.helix_slope_deviation" valueReference="83" description="pinion helix slope deviation f_Hbeta (ISO 1328-1) over the face, in the plane of action; &gt; 0 opens the clearance toward z = b" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-0.0005" max="0.0005" start="0"/>
    <Float64 name="wheel.helix_slope_deviation" valueReference="84" description="wheel helix slope deviation f_Hbeta (ISO 1328-1) over the face, in the plane of action; &gt; 0 opens the clearance toward z = b" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="-0.0005" max="0.0005" start="0"/>
    <Int32 name="wear.update_lag" valueReference="85" description="mesh periods from the step at which the wear reaches the update threshold to the step from which the updated surfaces and LTCA tables apply (0 = that step, tables built on the step path; &gt; 0 = built off the step path, results independent of thread timing)" causality="parameter" variability="fixed" min="0" max="100000" start="0"/>
    <Int32 name="threads" valueReference="86" description="1 = worker threads build the LTCA tables (positions in parallel; lagged surface updates in a background thread), 0 = no threads, for importers that forbid them (same results)" causality="parameter" variability="fixed" min="0" max="1" start="1"/>
    <Float64 name="tooth_compliance_factor" valueReference="92" description="factor on the potential-energy tooth compliance (bending + shear + axial) of the slices (0 = automatic: the gear-body FE level, docs/calibration.md; 1 = uncalibrated)" causality="parameter" variability="fixed" min="0" max="10" start="0"/>
    <Float64 name="foundation_compliance_factor" valueReference="93" description="factor on the fillet-foundation compliance (Sainsot 2004) of the slices (0 = automatic: the gear-body FE level, docs/calibration.md; 1 = uncalibrated)" causality="parameter" variability="fixed" min="0" max="10" start="0"/>
    <Float64 name="real_gear_factor" valueReference="94" description="ISO 6336-1 correction factor C_M: tooth compliances / C_M (1 = off, the default; ISO 6336-1 takes 0.8 for solid disc gears)" causality="parameter" variability="fixed" min="0.5" max="1" start="1"/>
    <Float64 name="oil_temperature" valueReference="95" description="oil (inlet) temperature: viscosity (ASTM D341), pressure-viscosity coefficient, film thickness (Eq. 15), wear coefficient (Eq. 13) and mesh friction follow it" causality="input" variability="continuous" unit="K" displayUnit="degC" min="253.15" max="423.15" start="367.15"/>
    <Float64 name="lubricant.reference_temperature" valueReference="96" description="temperature at which lubricant.dynamic_viscosity and lubricant.pressure_viscosity hold (default: 94 degC, where an ISO VG 46 mineral oil has the paper&apos;s 6.5 mPa s)" causality="parameter" variability="fixed" unit="K" displayUnit="degC" min="253.15" max="423.15" start="367.15"/>
    <Float64 name="lubricant.viscosity_grade" valueReference="97" description="ISO VG grade (ISO 3448: 22, 32, 46, 68, 100, 150, 220, 320, 460, 680) of a mineral oil: nu_40 = grade mm2/s, nu_100 typical of VI 95-100 (0 = lubricant.viscosity_40 and _100)" causality="parameter" variability="fixed" min="0" max="680" start="46"/>
    <Float64 name="lubricant.viscosity_40" valueReference="98" description="kinematic viscosity at 40 degC (ASTM D341 line; 0 = from lubricant.viscosity_grade)" causality="parameter" variability="fixed" unit="m2/s" displayUnit="mm2/s" min="0" max="0.01" start="0"/>
    <Float64 name="lubricant.viscosity_100" valueReference="99" description="kinematic viscosity at 100 degC (ASTM D341 line; 0 = from lubricant.viscosity_grade)" causality="parameter" variability="fixed" unit="m2/s" displayUnit="mm2/s" min="0" max="0.001" start="0"/>
    <Float64 name="lubricant.density" valueReference="100" description="oil density at 15 degC (thermal expansion 6.5e-4 1/K)" causality="parameter" variability="fixed" unit="kg/m3" min="700" max="1200" start="880"/>
    <Float64 name="friction.coefficient" valueReference="101" description="constant mesh coefficient of friction (0 = local coefficient at every LTCA contact point after Schlenk, ISO/TR 14179-2)" causality="parameter" variability="fixed" min="0" max="0.3" start="0"/>
    <Float64 name="friction.lubricant_factor" valueReference="102" description="lubricant factor X_L of the friction coefficient (ISO/TR 14179-2: 1 mineral oil; 0 = lossless mesh)" causality="parameter" variability="fixed" min="0" max="2" start="1"/>
    <Int32 name="friction.rig_torque_loss" valueReference="103" description="rig interface: 1 = output_torque carries the mesh loss (i eta T), 0 = lossless output_torque (the loss outputs are computed either way; the coupled interfaces always carry it)" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="mesh_misalignment_input" valueReference="104" description="run-time (load-dependent) mesh misalignment added to mesh_misalignment; the LTCA is solved again when the total changes by more than mesh_misalignment_tolerance" causality="input" variability="continuous" unit="m" displayUnit="um" min="-0.0005" max="0.0005" start="0"/>
    <Float64 name="mesh_misalignment_tolerance" valueReference="105" description="change of mesh_misalignment + mesh_misalignment_input that makes the LTCA tables be solved again" causality="parameter" variability="fixed" unit="m" displayUnit="um" min="1e-9" max="0.0001" start="5e-7"/>
    <Float64 name="lubricant.pressure_viscosity_exponent" valueReference="106" description="exponent t of alpha(T) = alpha_ref (eta(T)/eta_ref)^t (Gold et al. 2001, mineral oils: 0.1348)" causality="parameter" variability="fixed" min="0" max="0.5" start="0.1348"/>
    <Int32 name="wear.sample_interval" valueReference="107" description="mesh cycles per booked mesh cycle m: the wear of one mesh cycle in each block of m (its place drawn by a fixed hash of the block) is booked with weight m (1 = every cycle, the paper&apos;s method; &gt; 1 = faster, a sampling of the mesh cycles whose error docs/surface_updates.md measures)" causality="parameter" variability="fixed" min="1" max="1000" start="1"/>
    <Float64 name="mesh_force" valueReference="1001" description="dynamic mesh force along the line of action" causality="output" variability="continuous" unit="N"/>
    <Float64 name="transmission_error" valueReference="1002" description="dynamic transmission error along the line of action" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="static_transmission_error" valueReference="1003" description="loaded static transmission error (LTCA) at the current mesh position" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="mesh_stiffness" valueReference="1004" description="time-varying mesh stiffness at the current mesh position and load" causality="output" variability="continuous" unit="N/m" displayUnit="N/um"/>
    <Float64 name="mesh_error" valueReference="1005" description="mesh error excitation (modifications, deviations and wear) at the current mesh position" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="contact_stress_max" valueReference="1006" description="largest contact stress on the flanks at the current mesh position" causality="output" variability="continuous" unit="Pa" displayUnit="MPa"/>
    <Float64 name="output_speed" valueReference="1007" description="wheel (output) angular speed" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="output_torque" valueReference="1008" description="torque transmitted to the wheel (output) by the mesh force" causality="output" variability="continuous" unit="N.m"/>
    <Float64 name="pinion.x" valueReference="1009" description="pinion vibration displacement along x" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="pinion.y" valueReference="1010" description="pinion vibration displacement along y" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="pinion.z" valueReference="1011" description="pinion vibration displacement along z (axial)" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="wheel.x" valueReference="1012" description="wheel vibration displacement along x" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="wheel.y" valueReference="1013" description="wheel vibration displacement along y" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="wheel.z" valueReference="1014" description="wheel vibration displacement along z (axial)" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="pinion.wear_depth_max" valueReference="1015" description="largest accumulated wear depth on the pinion flank" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="wheel.wear_depth_max" valueReference="1016" description="largest accumulated wear depth on the wheel flank" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="wear_cycles" valueReference="1017" description="physical pinion revolutions accounted for by the wear model (simulated revolutions x wear.acceleration)" causality="output" variability="continuous"/>
    <Float64 name="surface_updates" valueReference="1018" description="number of tooth surface updates (Eq. 16) so far (drive and coast flanks)" causality="output" variability="discrete"/>
    <Float64 name="pinion.coast_wear_depth_max" valueReference="1019" description="largest accumulated wear depth on the pinion coast flank" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="wheel.coast_wear_depth_max" valueReference="1020" description="largest accumulated wear depth on the wheel coast flank" causality="output" variability="continuous" unit="m" displayUnit="um"/>
    <Float64 name="mesh_power_loss" valueReference="1027" description="mesh friction loss power: local coefficient of friction at every LTCA contact point (Schlenk, ISO/TR 14179-2) times normal load times sliding speed" causality="output" variability="continuous" unit="W"/>
    <Float64 name="mesh_efficiency" valueReference="1028" description="mesh efficiency P_out/P_in (1 without load); the coupled interfaces&apos; torque balance carries it (steady state flange_b.tau = -i eta flange_a.tau)" causality="output" variability="continuous"/>
    <Float64 name="pinion.wear_depth" valueReference="2001" description="pinion wear depth map, n_profile x n_face, row-major (profile index first)" causality="output" variability="continuous" unit="m" displayUnit="um">
      <Dimension valueReference="23"/>
      <Dimension valueReference="24"/>
    </Float64>
    <Float64 name="wheel.wear_depth" valueReference="2002" description="wheel wear depth map, n_profile x n_face, row-major (profile index first)" causality="output" variability="continuous" unit="m" displayUnit="um">
      <Dimension valueReference="23"/>
      <Dimension valueReference="24"/>
    </Float64>
    <Float64 name="pinion.contact_stress" valueReference="2003" description="pinion contact stress map of the latest mesh passage, n_profile x n_face, row-major (profile index first)" causality="output" variability="continuous" unit="Pa" displayUnit="MPa">
      <Dimension valueReference="23"/>
      <Dimension valueReference="24"/>
    </Float64>
    <Float64 name="wheel.contact_stress" valueReference="2004" description="wheel contact stress map of the latest mesh passage, n_profile x n_face, row-major (profile index first)" causality="output" variability="continuous" unit="Pa" displayUnit="MPa">
      <Dimension valueReference="23"/>
      <Dimension valueReference="24"/>
    </Float64>
    <Float64 name="pinion.profile_roll" valueReference="2005" description="roll distance (radius of curvature sqrt(r^2 - r_b^2)) of each pinion profile grid point" causality="output" variability="discrete" unit="m" displayUnit="mm">
      <Dimension valueReference="23"/>
    </Float64>
    <Float64 name="wheel.profile_roll" valueReference="2006" description="roll distance (radius of curvature sqrt(r^2 - r_b^2)) of each wheel profile grid point" causality="output" variability="discrete" unit="m" displayUnit="mm">
      <Dimension valueReference="23"/>
    </Float64>
    <Float64 name="face_position" valueReference="2007" description="face position of each slice centre across the face width" causality="output" variability="discrete" unit="m" displayUnit="mm">
      <Dimension valueReference="24"/>
    </Float64>
    <Float64 name="pinion.coast_wear_depth" valueReference="2008" description="pinion coast-flank wear depth map, n_profile x n_face, row-major (profile index first)" causality="output" variability="continuous" unit="m" displayUnit="um">
      <Dimension valueReference="23"/>
      <Dimension valueReference="24"/>
    </Float64>
    <Float64 name="wheel.coast_wear_depth" valueReference="2009" description="wheel coast-flank wear depth map, n_profile x n_face, row-major (profile index first)" causality="output" variability="continuous" unit="m" displayUnit="um">
      <Dimension valueReference="23"/>
      <Dimension valueReference="24"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1001" dependencies=""/>
    <Output valueReference="1002" dependencies=""/>
    <Output valueReference="1003" dependencies=""/>
    <Output valueReference="1004" dependencies=""/>
    <Output valueReference="1005" dependencies=""/>
    <Output valueReference="1006" dependencies=""/>
    <Output valueReference="1007" dependencies="12" dependenciesKind="constant"/>
    <Output valueReference="1008" dependencies="11" dependenciesKind="constant"/>
    <Output valueReference="1009" dependencies=""/>
    <Output valueReference="1010" dependencies=""/>
    <Output valueReference="1011" dependencies=""/>
    <Output valueReference="1012" dependencies=""/>
    <Output valueReference="1013" dependencies=""/>
    <Output valueReference="1014" dependencies=""/>
    <Output valueReference="1015" dependencies=""/>
    <Output valueReference="1016" dependencies=""/>
    <Output valueReference="1017" dependencies=""/>
    <Output valueReference="1018" dependencies=""/>
    <Output valueReference="1019" dependencies=""/>
    <Output valueReference="1020" dependencies=""/>
    <Output valueReference="1027" dependencies=""/>
    <Output valueReference="1028" dependencies=""/>
    <Output valueReference="2001" dependencies=""/>
    <Output valueReference="2002" dependencies=""/>
    <Output valueReference="2003" dependencies=""/>
    <Output valueReference="2004" dependencies=""/>
    <Output valueReference="2005" dependencies=""/>
    <Output valueReference="2006" dependencies=""/>
    <Output valueReference="2007" dependencies=""/>
    <Output valueReference="2008" dependencies=""/>
    <Output valueReference="2009" dependencies=""/>
    <InitialUnknown valueReference="1001"/>
    <InitialUnknown valueReference="1002"/>
    <InitialUnknown valueReference="1003"/>
    <InitialUnknown valueReference="1004"/>
    <InitialUnknown valueReference="1005"/>
    <InitialUnknown valueReference="1006"/>
    <InitialUnknown valueReference="1007"/>
    <InitialUnknown valueReference="1008"/>
    <InitialUnknown valueReference="1009"/>
    <InitialUnknown valueReference="1010"/>
    <InitialUnknown valueReference="1011"/>
    <InitialUnknown valueReference="1012"/>
    <InitialUnknown valueReference="1013"/>
    <InitialUnknown valueReference="1014"/>
    <InitialUnknown valueReference="1015"/>
    <InitialUnknown valueReference="1016"/>
    <InitialUnknown valueReference="1017"/>
    <InitialUnknown valueReference="1018"/>
    <InitialUnknown valueReference="1019"/>
    <InitialUnknown valueReference="1020"/>
    <InitialUnknown valueReference="1027"/>
    <InitialUnknown valueReference="1028"/>
    <InitialUnknown valueReference="2001"/>
    <InitialUnknown valueReference="2002"/>
    <InitialUnknown valueReference="2003"/>
    <InitialUnknown valueReference="2004"/>
    <InitialUnknown valueReference="2005"/>
    <InitialUnknown valueReference="2006"/>
    <InitialUnknown valueReference="2007"/>
    <InitialUnknown valueReference="2008"/>
    <InitialUnknown valueReference="2009"/>
  </ModelStructure>
</fmiModelDescription>
