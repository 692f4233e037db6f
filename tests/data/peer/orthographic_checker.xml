<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): an
     orthographic sensor (64×48, so the view is [-1, 1] × [-0.75, 0.75] before to_world's scale of
     1.6), looking down at an angle on a diffuse checkerboard floor and two diffuse spheres, lit by
     an rgb point light and a dim grey sky. Checks the orthographic view's extent, aspect and
     orientation, and its parallel rays. Mitsuba 3 syntax; loads unchanged in Mitsuba 3.9 and in
     spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="orthographic">
    <transform name="to_world">
      <scale x="1.6" y="1.6"/>
      <lookat origin="1.5, 2.5, 3" target="0, 0, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.08"/></emitter>
  <emitter type="point">
    <point name="position" x="-2" y="4" z="2"/>
    <rgb name="intensity" value="12, 11, 9"/>
  </emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance">
        <rgb name="color0" value="0.8"/><rgb name="color1" value="0.15, 0.3, 0.5"/>
        <transform name="to_uv"><scale x="5" y="5"/></transform>
      </texture>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.3" y="0.45" z="0.1"/><float name="radius" value="0.45"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.25, 0.15"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.7" y="0.25" z="-0.6"/><float name="radius" value="0.25"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.3"/></bsdf>
  </shape>
</scene>
