<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): two
     roughplastic spheres under the synthetic sky.exr. Left: no `distribution` given, so both
     renderers use their default (Mitsuba's is beckmann), alpha 0.15, index 1.5, a blue-green
     base. Right: GGX, alpha 0.35, index 1.9, nonlinear, an orange base and a specular factor.
     Mitsuba 3 syntax; loads unchanged in Mitsuba 3.9 and in spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="8"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="32"/>
    <transform name="to_world"><lookat origin="0, 0.6, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="64"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="envmap">
    <string name="filename" value="sky.exr"/>
    <float name="scale" value="1.5"/>
  </emitter>
  <shape type="sphere">
    <point name="center" x="-0.6" y="0" z="0"/><float name="radius" value="0.5"/>
    <bsdf type="roughplastic">
      <float name="alpha" value="0.15"/>
      <float name="int_ior" value="1.5"/>
      <float name="ext_ior" value="1.0"/>
      <rgb name="diffuse_reflectance" value="0.1, 0.45, 0.55"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.6" y="0" z="0"/><float name="radius" value="0.5"/>
    <bsdf type="roughplastic">
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.35"/>
      <float name="int_ior" value="1.9"/>
      <float name="ext_ior" value="1.0"/>
      <boolean name="nonlinear" value="true"/>
      <rgb name="diffuse_reflectance" value="0.8, 0.35, 0.1"/>
      <float name="specular_reflectance" value="0.8"/>
    </bsdf>
  </shape>
</scene>
