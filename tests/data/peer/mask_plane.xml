<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): a two-sided
     diffuse plane behind a `mask` whose opacity is a checkerboard of 1 and 0.25 (as a float, so in
     Mitsuba's eval_1 order), in front of a diffuse wall, lit by a point light and a dim sky.
     Checks the mask's pass-through, its opacity lookup, the shadow it casts, and light sampling
     through the partly open squares. Mitsuba 3 syntax; loads unchanged in Mitsuba 3.9 and in
     spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="to_world"><lookat origin="0.5, 0.8, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
  <emitter type="point">
    <point name="position" x="1.5" y="2" z="3"/>
    <rgb name="intensity" value="20"/>
  </emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="1"/><rotate y="1" angle="15"/><translate z="0.5"/></transform>
    <bsdf type="mask">
      <texture name="opacity" type="checkerboard">
        <float name="color0" value="1"/><float name="color1" value="0.25"/>
        <transform name="to_uv"><scale x="3" y="3"/></transform>
      </texture>
      <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.15"/></bsdf></bsdf>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="3"/><translate z="-1"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.4"/></bsdf>
  </shape>
</scene>
