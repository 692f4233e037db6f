<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): a floor and
     a sphere whose diffuse and rough-plastic BSDFs are bump-mapped by a grey 16×16 image (raw,
     bilinear, tiled 3×), lit from a low angle by a point light and a dim sky. Checks the bump
     map's tilted normal: the height's gradient in uv, its scale and sign, and the surfaces' ∂p/∂u,
     ∂p/∂v (a rectangle's and a sphere's). Mitsuba 3 syntax; loads unchanged in Mitsuba 3.9 and in
     spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="to_world"><lookat origin="0, 2.5, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.05"/></emitter>
  <emitter type="point">
    <point name="position" x="-4" y="1.2" z="1"/>
    <rgb name="intensity" value="40"/>
  </emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="bumpmap">
      <texture name="height" type="bitmap">
        <string name="filename" value="quadrants_grey_16x16.jpg"/>
        <boolean name="raw" value="true"/>
        <transform name="to_uv"><scale x="3" y="3"/></transform>
      </texture>
      <float name="scale" value="0.05"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.6" y="0.6" z="0.3"/><float name="radius" value="0.6"/>
    <bsdf type="bumpmap">
      <texture name="height" type="bitmap">
        <string name="filename" value="quadrants_grey_16x16.jpg"/>
        <boolean name="raw" value="true"/>
        <transform name="to_uv"><scale x="4" y="2"/></transform>
      </texture>
      <float name="scale" value="0.01"/>
      <bsdf type="roughplastic">
        <string name="distribution" value="ggx"/><float name="alpha" value="0.2"/>
        <rgb name="diffuse_reflectance" value="0.2, 0.4, 0.7"/>
      </bsdf>
    </bsdf>
  </shape>
</scene>
