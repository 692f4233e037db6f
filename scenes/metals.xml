<scene version="3.0.0">
    <!-- Gold, silver and copper spheres from measured complex indices (n + ik, core/data/conductors),
         smooth in the front row (conductor) and rough behind (roughconductor, GGX alpha =
         $alpha). A checkerboard floor and two soft boxes give the mirrors something to reflect;
         a dim sky fills the rest.
           spectra render scenes/metals.xml -o out/metals.exr
           spectra render scenes/metals.xml -D alpha=0.3 -o out/metals_rougher.exr -->
    <default name="alpha" value="0.15"/>
    <default name="spp" value="64"/>
    <default name="resolution_x" value="320"/>
    <default name="resolution_y" value="240"/>

    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 4.2, 6.5" target="0, 0.2, 0.1" up="0, 1, 0"/>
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

    <bsdf type="conductor" id="gold"><string name="material" value="Au"/></bsdf>
    <bsdf type="conductor" id="silver"><string name="material" value="Ag"/></bsdf>
    <bsdf type="conductor" id="copper"><string name="material" value="Cu"/></bsdf>
    <bsdf type="roughconductor" id="rough_gold">
        <string name="material" value="Au"/>
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="$alpha"/>
    </bsdf>
    <bsdf type="roughconductor" id="rough_silver">
        <string name="material" value="Ag"/>
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="$alpha"/>
    </bsdf>
    <bsdf type="roughconductor" id="rough_copper">
        <string name="material" value="Cu"/>
        <string name="distribution" value="ggx"/>
        <float name="alpha" value="$alpha"/>
    </bsdf>

    <!-- Floor: y = 0, a grey checkerboard (8 × 8 squares over the 12 × 12 plane). -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="6" y="6" z="1"/>
            <rotate x="1" angle="-90"/>
        </transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <spectrum name="color0" value="0.08"/>
                <spectrum name="color1" value="0.6"/>
                <transform name="to_uv">
                    <scale x="8" y="8"/>
                </transform>
            </texture>
        </bsdf>
    </shape>

    <shape type="sphere">
        <point name="center" x="-1.5" y="0.6" z="1.2"/>
        <float name="radius" value="0.6"/>
        <ref id="gold"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.6" z="1.2"/>
        <float name="radius" value="0.6"/>
        <ref id="silver"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="0.6" z="1.2"/>
        <float name="radius" value="0.6"/>
        <ref id="copper"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.5" y="0.6" z="-1.0"/>
        <float name="radius" value="0.6"/>
        <ref id="rough_gold"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.6" z="-1.0"/>
        <float name="radius" value="0.6"/>
        <ref id="rough_silver"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.5" y="0.6" z="-1.0"/>
        <float name="radius" value="0.6"/>
        <ref id="rough_copper"/>
    </shape>

    <!-- Two soft boxes, upper left and upper right, facing the spheres. -->
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.8" z="1"/>
            <rotate x="1" angle="110"/>
            <rotate y="1" angle="-35"/>
            <translate x="-3" y="3.5" z="3"/>
        </transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0"/></bsdf>
        <emitter type="area"><spectrum name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale x="1.2" y="0.8" z="1"/>
            <rotate x="1" angle="110"/>
            <rotate y="1" angle="35"/>
            <translate x="3" y="3.5" z="3"/>
        </transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0"/></bsdf>
        <emitter type="area"><spectrum name="radiance" value="6"/></emitter>
    </shape>

    <emitter type="constant">
        <spectrum name="radiance" value="0.15"/>
    </emitter>
</scene>
