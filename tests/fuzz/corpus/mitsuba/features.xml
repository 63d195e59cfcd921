<!-- Radiant's Mitsuba import test scene: one of each supported shape, BSDF and light.
     A floor (rectangle) with a gold sphere, a glass sphere, a red plastic cube, a copper disk
     and a silver cylinder, lit by a spot from above, a directional light, a point light, a
     small area-lit sphere and a dim constant environment. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path">
        <integer name="max_depth" value="8"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world">
            <lookat origin="0, 3, 9" target="0, 0.8, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="480"/>
            <integer name="height" value="270"/>
        </film>
    </sensor>

    <bsdf type="twosided" id="floor">
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
        </bsdf>
    </bsdf>
    <bsdf type="conductor" id="gold">
        <string name="material" value="Au"/>
    </bsdf>
    <bsdf type="dielectric" id="glass">
        <string name="int_ior" value="bk7"/>
    </bsdf>
    <bsdf type="roughplastic" id="red-plastic">
        <rgb name="diffuse_reflectance" value="0.7, 0.08, 0.05"/>
        <float name="alpha" value="0.15"/>
        <string name="distribution" value="ggx"/>
    </bsdf>

    <shape type="rectangle">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="6"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-2.2" y="0.8" z="0"/>
        <float name="radius" value="0.8"/>
        <ref id="gold"/>
    </shape>
    <shape type="sphere">
        <transform name="to_world">
            <scale value="0.8"/>
            <translate x="0" y="0.8" z="1.2"/>
        </transform>
        <ref id="glass"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate y="1" angle="30"/>
            <translate x="2.2" y="0.6" z="0"/>
        </transform>
        <ref id="red-plastic"/>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <rotate y="1" angle="-20"/>
            <scale value="0.9"/>
            <translate x="0" y="1.2" z="-2"/>
        </transform>
        <bsdf type="roughconductor">
            <string name="material" value="Cu"/>
            <float name="alpha" value="0.2"/>
            <string name="distribution" value="ggx"/>
        </bsdf>
    </shape>
    <shape type="cylinder">
        <point name="p0" value="-4, 0, -2"/>
        <point name="p1" value="-4, 2.5, -2"/>
        <float name="radius" value="0.3"/>
        <bsdf type="twosided">
            <bsdf type="conductor">
                <string name="material" value="Ag"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="3.5" y="2.5" z="-2"/>
        <float name="radius" value="0.25"/>
        <emitter type="area">
            <rgb name="radiance" value="20, 16, 10"/>
        </emitter>
    </shape>

    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="0, 6, 1" target="0, 0, 0.5" up="0, 0, 1"/>
        </transform>
        <float name="cutoff_angle" value="25"/>
        <rgb name="intensity" value="60, 60, 55"/>
    </emitter>
    <emitter type="directional">
        <vector name="direction" value="1, -1, -1"/>
        <rgb name="irradiance" value="0.6, 0.65, 0.8"/>
    </emitter>
    <emitter type="point">
        <point name="position" value="-3, 3, 3"/>
        <float name="intensity" value="8"/>
    </emitter>
    <emitter type="constant">
        <rgb name="radiance" value="0.08, 0.09, 0.12"/>
    </emitter>
</scene>
