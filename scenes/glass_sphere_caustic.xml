<scene version="3.0.0">
    <!-- A glass ball (n = 1.5, not dispersive) over a diffuse floor under a small area light: the
         ball focuses the light into a bright caustic on the floor, light that reaches the camera
         by a light-specular-diffuse-eye path (LSDE). Camera paths find the small light through
         the ball only by chance; light paths (`ptracer`) carry it there directly. The ball lens's
         focal length from its centre is n r / (2 (n − 1)) = 0.75 for r = 0.5, so at a height of
         0.8 the focus lies just below the floor and the caustic is a small bright disk inside the
         ball's shadow. Mitsuba 3 loads it as it is (bench/ptracer_caustic_bench.py renders it
         with both). The ball itself shows black under `ptracer`, which cannot see a caustic
         through glass (LS+E); under `path` it shows the refracted floor. -->
    <default name="spp" value="16"/>
    <default name="integrator" value="ptracer"/>
    <default name="max_depth" value="8"/>

    <integrator type="$integrator">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 2.6, 3.4" target="0, 0.2, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="320"/>
            <integer name="height" value="240"/>
            <string name="pixel_format" value="rgb"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <!-- The floor: y = 0, normal +y, 8 × 8. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="4"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.8, 0.8"/>
        </bsdf>
    </shape>

    <!-- The ball. -->
    <shape type="sphere">
        <point name="center" x="0" y="0.8" z="0"/>
        <float name="radius" value="0.5"/>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>

    <!-- The light: a 0.2 × 0.2 square at height 4 facing down, over the ball. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.1"/>
            <rotate x="1" angle="90"/>
            <translate y="4"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="800, 800, 800"/>
        </emitter>
    </shape>
</scene>
