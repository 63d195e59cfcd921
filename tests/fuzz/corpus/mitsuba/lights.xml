<?xml version="1.0" encoding="utf-8"?>
<scene version="3.0.0">
  <sensor type="perspective">
    <transform name="to_world"><lookat origin="3, 3, 3" target="0, 0, 0" up="0, 0, 1"/></transform>
  </sensor>
  <emitter type="point">
    <point name="position" value="0, 0, 4"/>
    <rgb name="intensity" value="10"/>
  </emitter>
  <emitter type="directional">
    <vector name="direction" value="0, 0, -1"/>
    <rgb name="irradiance" value="1, 1, 1"/>
  </emitter>
  <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
  <bsdf type="plastic" id="p"><rgb name="diffuse_reflectance" value="0.2, 0.4, 0.8"/></bsdf>
  <shape type="disk"><ref id="p"/></shape>
</scene>
