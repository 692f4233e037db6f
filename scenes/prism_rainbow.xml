<scene version="3.0.0">
    <!-- A beam of white light through a slit and an SF11 prism (Schott's Sellmeier index, strongly
         dispersive: n = 1.819 at 450 nm, 1.791 at 550, 1.777 at 650) throws its spectrum on a
         white wall. The prism's apex angle is 60° and the beam meets its left face at 63.58°, the
         angle of minimum deviation at 550 nm, so 550 nm leaves the right face at 63.58° (deviated
         67.17°), 450 nm is bent 3.9° more and 650 nm 1.8° less. The light is a spot (a point:
         no camera path can ever reach it through the glass), so only light paths render the
         rainbow: `ptracer` or `sppm`. Everything lies in the plane z = 0; the slit and the
         prism's axis run along z, so the spectrum is a band across the wall. A faint sky
         (-D ambient=0.01) shows the wall too, at the cost of the particle tracer's noise on it.
         tests/core/prism_rainbow_test.cpp checks where 450, 550 and 650 nm land against Snell's
         law. -->
    <default name="spp" value="64"/>
    <default name="integrator" value="ptracer"/>
    <default name="ambient" value="0"/>
    <default name="width" value="320"/>
    <default name="height" value="240"/>
    <default name="spectral_bins" value="0"/>

    <integrator type="$integrator">
        <integer name="max_depth" value="8"/>
    </integrator>

    <!-- In front of the wall, above the plane of the beam, looking at the 550 nm spot. -->
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0.834, -0.243, 0.9" target="2.3327, -1.2385, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$width"/>
            <integer name="height" value="$height"/>
            <integer name="spectral_bins" value="$spectral_bins"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <!-- The light, 3 units before the prism's left face along the beam (rising at 33.58°): a spot
         whose cone (2°) just covers the slit. -->
    <emitter type="spot">
        <rgb name="intensity" value="120, 120, 120"/>
        <float name="cutoff_angle" value="2"/>
        <float name="beam_width" value="2"/>
        <transform name="to_world">
            <lookat origin="-2.74927, -1.51508, 0" target="-0.25, 0.144338, 0" up="0, 0, 1"/>
        </transform>
    </emitter>

    <!-- The slit, halfway: two black boards 1 × 2 across the beam with a gap of 0.03 between them. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="1"/>
            <lookat origin="-1.78450, -0.256332, 0" target="-0.95144, 0.297414, 0" up="0, 0, 1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="0.5" y="1"/>
            <lookat origin="-1.21477, -1.11441, 0" target="-0.38170, -0.560667, 0" up="0, 0, 1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
    </shape>

    <!-- The prism (scenes/meshes/prism.obj): apex up, side 1, centred on the origin. -->
    <shape type="obj">
        <string name="filename" value="meshes/prism.obj"/>
        <!-- Flat faces: without this, the normals of an OBJ without normals are smoothed across
             the edges (as in Mitsuba), which would bend the beam like a lens. -->
        <boolean name="face_normals" value="true"/>
        <bsdf type="dielectric">
            <string name="int_ior" value="glass:sf11"/>
            <float name="ext_ior" value="1.0"/>
        </bsdf>
    </shape>

    <!-- The wall, 2.5 units beyond the right face along the 550 nm beam and square to it. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="1.2"/>
            <lookat origin="2.33272, -1.23851, 0" target="1.49963, -0.685372, 0" up="0, 0, 1"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.9, 0.9, 0.9"/>
        </bsdf>
    </shape>

    <emitter type="constant">
        <rgb name="radiance" value="$ambient, $ambient, $ambient"/>
    </emitter>
</scene>
