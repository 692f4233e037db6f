<scene version="3.0.0">
    <!-- Brushed-looking gold under a thin titania film (right), beside the same rough gold bare
         (left): the film's Airy sum over gold's complex index (core/data/conductors/Au.csv) is
         taken at each microfacet's own angle (roughconductor.h), so the interference colour of
         gold_film_sphere.xml (rose-magenta at `$thickness` = 230 nm, n = 2.6) spreads over the
         blurred highlights and shifts towards the rim. `$alpha` is the GGX roughness of both.
         Lit by the sky (a uniform D65 environment) behind a black backdrop, as gold_film_sphere.xml.
           spectra render scenes/rough_gold_film.xml -o out/rough_gold_film.exr
           spectra render scenes/rough_gold_film.xml -D alpha=0.35 -D thickness=120 -o out/rough_gold_120.exr -->
    <default name="thickness" value="230"/>
    <default name="film_ior" value="2.6"/>
    <default name="alpha" value="0.15"/>
    <default name="spp" value="128"/>
    <default name="resolution_x" value="320"/>
    <default name="resolution_y" value="240"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="34"/>
        <transform name="to_world">
            <lookat origin="0, 0.9, 5.2" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$resolution_x"/>
            <integer name="height" value="$resolution_y"/>
            <rfilter type="gaussian"/>
        </film>
    </sensor>

    <emitter type="constant">
        <spectrum name="radiance" type="d65">
            <float name="scale" value="0.75"/>
        </spectrum>
    </emitter>

    <!-- Bare rough gold. -->
    <shape type="sphere">
        <point name="center" x="-1.1" y="0" z="0"/>
        <float name="radius" value="0.9"/>
        <bsdf type="roughconductor">
            <string name="material" value="Au"/>
            <string name="distribution" value="ggx"/>
            <float name="alpha" value="$alpha"/>
        </bsdf>
    </shape>

    <!-- Rough gold under the film. -->
    <shape type="sphere">
        <point name="center" x="1.1" y="0" z="0"/>
        <float name="radius" value="0.9"/>
        <bsdf type="thinfilm">
            <float name="thickness" value="$thickness"/>
            <float name="film_ior" value="$film_ior"/>
            <bsdf type="roughconductor">
                <string name="material" value="Au"/>
                <string name="distribution" value="ggx"/>
                <float name="alpha" value="$alpha"/>
            </bsdf>
        </bsdf>
    </shape>

    <!-- Black backdrop behind, dark floor below: what the spheres reflect there is dark, so the
         sky's reflection carries the colour. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="12" y="8" z="1"/>
            <translate z="-4"/>
        </transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.003"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="30" y="30" z="1"/>
            <rotate x="1" angle="-90"/>
            <translate y="-0.9"/>
        </transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.03"/></bsdf>
    </shape>
</scene>
