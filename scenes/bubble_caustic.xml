<scene version="3.0.0">
    <!-- The soap bubble of soap_bubble.xml (a thin-walled water film, `$thickness` nm) above a
         white floor, lit by one small light high up and to the side. The film sends the light it
         reflects, R(λ), away in every direction and lets T(λ) = 1 − R(λ) straight through both
         walls, so the floor shows the bubble's coloured shadow, T(λ)², and around it a halo of the
         light reflected at grazing angles near the rim, where R is largest and most coloured.
         Camera paths reach the small light through the film only by chance (`-D integrator=path`
         shows that as noise); light paths carry it there directly, so `ptracer` is the default.
         The bubble itself shows black under `ptracer`, which cannot see it reflect the light
         (LS+E); under `path` it shows the coloured reflection. -->
    <default name="thickness" value="400"/>
    <default name="spp" value="64"/>
    <default name="integrator" value="ptracer"/>
    <default name="resolution_x" value="320"/>
    <default name="resolution_y" value="240"/>

    <integrator type="$integrator">
        <integer name="max_depth" value="12"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="1.2, 2.4, 4.8" target="0.9, -1.6, 0.4" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$resolution_x"/>
            <integer name="height" value="$resolution_y"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" x="0" y="0" z="0"/>
        <float name="radius" value="1"/>
        <bsdf type="thinfilm">
            <boolean name="thin_walled" value="true"/>
            <float name="thickness" value="$thickness"/>
            <string name="film_ior" value="water"/>
        </bsdf>
    </shape>

    <!-- The floor, 0.6 below the bubble. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="8"/>
            <rotate x="1" angle="-90"/>
            <translate y="-1.6"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.8, 0.8, 0.8"/>
        </bsdf>
    </shape>

    <!-- The light: a 0.2 × 0.2 square facing down, high up, left of and behind the bubble, aimed at its shadow. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.1"/>
            <lookat origin="-2.5, 5, -1" target="0.8, -1.6, 0.32" up="0, 1, 0"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0, 0, 0"/>
        </bsdf>
        <emitter type="area">
            <rgb name="radiance" value="1500, 1500, 1500"/>
        </emitter>
    </shape>
</scene>
