<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): a projector
     2 above a diffuse floor, aimed down at an angle, projects the four coloured quadrants of
     quadrants_16x16.jpg (nearest lookup) with a 50° field of view; a dim grey sky lights the rest.
     Checks the projector's image mapping (orientation, extent, aspect), its π·scale·D65·t(uv) /
     (z² cos θ) falloff, and the texture's colours as an emitted spectrum. Mitsuba 3 syntax; loads
     unchanged in Mitsuba 3.9 and in spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="60"/>
    <transform name="to_world"><lookat origin="0, 3.2, 3" target="0, 0, -0.2" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="constant"><rgb name="radiance" value="0.02"/></emitter>
  <emitter type="projector">
    <float name="scale" value="2"/>
    <float name="fov" value="50"/>
    <texture name="irradiance" type="bitmap">
      <string name="filename" value="quadrants_16x16.jpg"/>
      <string name="filter_type" value="nearest"/>
    </texture>
    <transform name="to_world"><lookat origin="0.3, 2, 0.8" target="0, 0, -0.3" up="0, 0, -1"/></transform>
  </emitter>
  <shape type="rectangle">
    <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
  </shape>
</scene>
