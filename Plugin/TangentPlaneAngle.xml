<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TangentPlaneAngle" class="vtkTangentPlaneAngle"
      label="Tangent Plane Angle">
      <Documentation
        short_help="The paper's robust angle between the two tangent planes of every edge, at several scales."
        long_help="For every mesh edge, estimates the two tangent planes on either side by robust region growing in a sphere centred at the edge midpoint (Vidal, Wolf, Dupont 2011, section 3) and writes the angle between their normals, at each sphere radius. Much less sensitive to noise than the dihedral angle.">
        Writes the edge lines of the input mesh (one line per mesh edge, the mesh's points;
        see docs/edge-lines-schema.md) with a TangentPlaneAngle cell array: one component per
        scale, named after the scale ("4%", or "4x" for multiples of the mean edge length),
        in degrees; 180 on border and non-manifold edges. For each edge and radius, the two
        triangles of the edge seed a right and a left region, separated by the plane through
        the edge that bisects them. Every triangle whose three vertices lie in the sphere,
        connected to the seeds or not, is visited in increasing distance of its barycentre to
        the separating plane and joins the region on its side when its normal is within the
        Acceptance Angle of the region's area-weighted mean normal; rejected triangles are
        tested once more at the end. The angle between the two final normals is the output.
        The field data records the parameters, the reference length and the nominal radii.
        Method, choices and measured accuracy: docs/tangent-plane-angle.md.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A triangle mesh (polygons are triangulated). Edge lines are refused:
          the estimator needs the triangles.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Scales" label="Scales" command="AddScale"
        clean_command="RemoveAllScales" repeat_command="1" number_of_elements_per_command="1"
        use_index="0" number_of_elements="9" default_values="4 7 10 13 16 19 22 25 28">
        <Documentation>Sphere radii, strictly increasing: percent of the scale reference, or
          multiples of the mean edge length when that is the reference. One output component
          each. The paper's: 4, 7, ..., 28 percent of the smallest bounding-box
          side.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScaleReference" label="Scale Reference"
        command="SetScaleReference" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Smallest bounding-box side"/>
          <Entry value="1" text="Bounding-box diagonal"/>
          <Entry value="2" text="Mean edge length"/>
          <Entry value="3" text="Radius of gyration"/>
        </EnumerationDomain>
        <Documentation>What the scales are relative to. The smallest bounding-box side is
          the paper's; on a thin plate it is a few edge lengths and every radius falls to
          the minimum radius, so the diagonal or the mean edge length is then the better
          choice.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AcceptanceAngle" label="Acceptance Angle"
        command="SetAcceptanceAngle" number_of_elements="1" default_values="23"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="90"/>
        <Documentation>A triangle joins a region when the angle between its normal and the
          region's current normal is below this (degrees). The paper's: 23.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumRadiusFactor" label="Minimum Radius Factor"
        command="SetMinimumRadiusFactor" number_of_elements="1" default_values="2"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The radius at an edge is never below this factor times the shortest
          edge of its two triangles, so that the smallest scales still see a neighbourhood
          (0: no minimum). The authors' code: 2.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RetestRejected" label="Retest Rejected"
        command="SetRetestRejected" number_of_elements="1" default_values="1"
        panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>When the growing ends, test every rejected triangle once more against
          the final region normal, as in the paper.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Feature Lines"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
