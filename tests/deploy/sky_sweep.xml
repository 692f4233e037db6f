<scene version="3.0.0">
  <default name="temperature" value="4000"/>
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
    <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="64"/></film>
  </sensor>
  <shape type="sphere"><float name="radius" value="1"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="5"/><translate value="0, 0, -1.5"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
  </shape>
  <emitter type="constant">
    <spectrum type="blackbody" name="radiance">
      <float name="temperature" value="$temperature"/>
      <string name="normalize" value="luminance"/>
    </spectrum>
  </emitter>
</scene>
