<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): three spheres
     of Mitsuba 3's Disney BSDFs under the synthetic sky.exr. Left: an opaque principled with every
     reflection lobe but the tints (metallic,
     sheen, clearcoat): Mitsuba's spectral variants tint with base_color over a luminance that
     skips the wavelengths' pdf (principled.h), which we do not copy. Middle: a principled glass
     (spec_trans, its own eta) with a little base colour. Right: a principledthin sheet with
     diffuse and specular transmission. Mitsuba 3 syntax; loads unchanged in Mitsuba 3.9 and in
     spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="8"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="36"/>
    <transform name="to_world"><lookat origin="0, 0.6, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="96"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="envmap">
    <string name="filename" value="sky.exr"/>
    <float name="scale" value="1.5"/>
  </emitter>
  <shape type="sphere">
    <point name="center" x="-1.05" y="0" z="0"/><float name="radius" value="0.45"/>
    <bsdf type="principled">
      <rgb name="base_color" value="0.8, 0.35, 0.1"/>
      <float name="metallic" value="0.4"/>
      <float name="roughness" value="0.35"/>
      <float name="sheen" value="0.6"/>
      <float name="clearcoat" value="0.8"/>
      <float name="clearcoat_gloss" value="0.3"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="0" z="0"/><float name="radius" value="0.45"/>
    <bsdf type="principled">
      <rgb name="base_color" value="0.7, 0.9, 0.8"/>
      <float name="spec_trans" value="0.9"/>
      <float name="roughness" value="0.2"/>
      <float name="eta" value="1.45"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.05" y="0" z="0"/><float name="radius" value="0.45"/>
    <bsdf type="principledthin">
      <rgb name="base_color" value="0.2, 0.5, 0.85"/>
      <float name="roughness" value="0.3"/>
      <float name="spec_trans" value="0.3"/>
      <float name="diff_trans" value="0.8"/>
      <float name="eta" value="1.33"/>
    </bsdf>
  </shape>
</scene>
