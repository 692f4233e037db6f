<scene version="3.0.0">
    <!-- scenes/glass_sphere_caustic.xml seen through a pane of glass: a glass ball (n = 1.5)
         focuses a small light into a caustic on a diffuse floor, and the camera sees the floor
         only through a 5 cm slab of glass (n = 1.5) standing between them. Every light path
         the camera sees is L S* D S S E: the particle tracer cannot join its vertices to the
         camera through the pane, and the path tracer finds the caustic through the ball only
         by chance. `sppm` renders it (tests/core/sppm_convergence_test.cpp,
         bench/sppm_convergence_bench.cpp). -->
    <default name="spp" value="16"/>
    <default name="width" value="320"/>
    <default name="height" value="240"/>
    <default name="photons" value="-1"/>
    <default name="max_depth" value="8"/>

    <integrator type="sppm">
        <integer name="max_depth" value="$max_depth"/>
        <integer name="photons_per_iteration" value="$photons"/>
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
            <integer name="width" value="$width"/>
            <integer name="height" value="$height"/>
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

    <!-- The pane: 5 × 4 × 0.05 at z = 1.8, between the camera and the ball; every camera ray
         crosses it. -->
    <shape type="cube">
        <transform name="to_world">
            <scale x="2.5" y="2" z="0.025"/>
            <translate x="0" y="2.01" z="1.8"/>
        </transform>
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
