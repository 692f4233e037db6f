<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): a thinlens
     sensor (aperture_radius 0.12, focused at 4.2 on the middle sphere) over three diffuse spheres
     at different depths on a diffuse checkerboard floor, lit by an rgb point light and a grey sky.
     Checks the lens sampling, the focal plane and the blur before and behind it, with the default
     field of view (focal_length 50mm on a 64×48 film). Mitsuba 3 syntax; loads unchanged in
     Mitsuba 3.9 and in spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="thinlens">
    <float name="aperture_radius" value="0.12"/>
    <float name="focus_distance" value="4.2"/>
    <transform name="to_world"><lookat origin="0, 1.2, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
  <emitter type="point">
    <point name="position" x="2" y="4" z="3"/>
    <rgb name="intensity" value="14, 12, 10"/>
  </emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance">
        <rgb name="color0" value="0.85"/><rgb name="color1" value="0.1, 0.15, 0.3"/>
        <transform name="to_uv"><scale x="10" y="10"/></transform>
      </texture>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.9" y="0.35" z="1.6"/><float name="radius" value="0.35"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.2, 0.15"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.1" y="0.4" z="0"/><float name="radius" value="0.4"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.75, 0.2"/></bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.2" y="0.45" z="-2.2"/><float name="radius" value="0.45"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf>
  </shape>
</scene>
