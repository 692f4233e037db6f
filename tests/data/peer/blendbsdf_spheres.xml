<?xml version="1.0"?>
<!-- Peer reference scene (tests/core/peer_image_test.cpp, bench/peer_references.py): two spheres
     of blendbsdf under sky.exr over a grey floor. The left blends a diffuse orange and a rough
     gold (GGX, alpha 0.25) by a checkerboard weight (0.15 and 0.85); the right blends rough
     silver (GGX, alpha 0.1) and a diffuse blue by 0.4. Checks the blend's value and sampling and
     the weight's texture lookup (a float checkerboard's squares, checkerboard.h). No delta
     component: Mitsuba 3.9.1 mixes a delta lobe's probability with the other's density and loses
     energy there (README, differences from Mitsuba). Mitsuba 3 syntax; loads unchanged in
     Mitsuba 3.9 and in spectra. -->
<scene version="3.0.0">
  <default name="spp" value="64"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 1, 4.5" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/><integer name="height" value="48"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <emitter type="envmap">
    <string name="filename" value="sky.exr"/>
    <float name="scale" value="1.5"/>
  </emitter>
  <shape type="sphere">
    <point name="center" x="-0.65" y="0" z="0"/><float name="radius" value="0.55"/>
    <bsdf type="blendbsdf">
      <texture name="weight" type="checkerboard">
        <float name="color0" value="0.15"/><float name="color1" value="0.85"/>
        <transform name="to_uv"><scale x="4" y="4"/></transform>
      </texture>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.35, 0.1"/></bsdf>
      <bsdf type="roughconductor">
        <string name="material" value="Au"/><string name="distribution" value="ggx"/>
        <float name="alpha" value="0.25"/>
      </bsdf>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.65" y="0" z="0"/><float name="radius" value="0.55"/>
    <bsdf type="blendbsdf">
      <float name="weight" value="0.4"/>
      <bsdf type="roughconductor">
        <string name="material" value="Ag"/><string name="distribution" value="ggx"/>
        <float name="alpha" value="0.1"/>
      </bsdf>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.45, 0.8"/></bsdf>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.55"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
  </shape>
</scene>
