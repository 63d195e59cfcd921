<scene version="3.0.0">
  <default name="spp" value="16"/>
  <integrator type="path">
    <integer name="max_depth" value="6"/>
  </integrator>
  <sensor type="perspective">
    <float name="fov" value="39.3"/>
    <transform name="to_world">
      <lookat origin="0, 1, 4" target="0, 1, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="independent">
      <integer name="sample_count" value="$spp"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/>
      <integer name="height" value="48"/>
    </film>
  </sensor>
  <bsdf type="diffuse" id="white">
    <rgb name="reflectance" value="0.7, 0.7, 0.7"/>
  </bsdf>
  <bsdf type="twosided" id="metal">
    <bsdf type="roughconductor">
      <string name="material" value="Au"/>
      <float name="alpha" value="0.1"/>
    </bsdf>
  </bsdf>
  <shape type="rectangle">
    <transform name="to_world">
      <rotate x="1" angle="-90"/>
      <scale value="2"/>
    </transform>
    <ref id="white"/>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <rotate x="1" angle="90"/>
      <scale x="0.3" y="0.3" z="0.3"/>
      <translate x="0" y="1.99" z="0"/>
    </transform>
    <ref id="white"/>
    <emitter type="area">
      <rgb name="radiance" value="8, 8, 8"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.3" y="0.4" z="0"/>
    <float name="radius" value="0.4"/>
    <ref id="metal"/>
  </shape>
  <shape type="cube">
    <transform name="to_world">
      <matrix value="0.2 0 0 -0.5  0 0.2 0 0.2  0 0 0.2 0  0 0 0 1"/>
    </transform>
    <bsdf type="dielectric">
      <float name="int_ior" value="1.5"/>
    </bsdf>
  </shape>
</scene>
