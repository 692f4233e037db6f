<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): a tilted
     diffuse cylinder with a checkerboard (its uv: u around, v along) and an upright emitting
     cylinder (an rgb area light on its outside), both open, over a diffuse floor under a dim grey
     sky, seen by a perspective sensor with a principal point offset. Checks the cylinder's
     intersection, normals, uv and frame against Mitsuba's, its area sampling as an emitter, and
     principal_point_offset_x/y. Mitsuba 3 syntax; loads unchanged in Mitsuba 3.9 and in spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <float name="principal_point_offset_x" value="0.08"/>
    <float name="principal_point_offset_y" value="-0.06"/>
    <transform name="to_world"><lookat origin="0.5, 2, 4.5" target="0, 0.4, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="64"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.05"/></emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
  </shape>
  <shape type="cylinder">
    <point name="p0" x="-1.1" y="0.3" z="0.4"/><point name="p1" x="0.6" y="0.5" z="0.9"/>
    <float name="radius" value="0.3"/>
    <bsdf type="twosided">
      <bsdf type="diffuse">
        <texture type="checkerboard" name="reflectance">
          <rgb name="color0" value="0.85, 0.8, 0.7"/><rgb name="color1" value="0.6, 0.1, 0.1"/>
          <transform name="to_uv"><scale x="8" y="3"/></transform>
        </texture>
      </bsdf>
    </bsdf>
  </shape>
  <shape type="cylinder">
    <transform name="to_world"><rotate y="1" angle="20"/><translate x="0.8" z="-0.8"/></transform>
    <point name="p0" x="0" y="0" z="0"/><point name="p1" x="0" y="1.4" z="0"/>
    <float name="radius" value="0.15"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="6, 5, 3.5"/></emitter>
  </shape>
</scene>
