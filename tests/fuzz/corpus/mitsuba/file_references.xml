<scene version="3.0.0">
  <shape type="obj"><string name="filename" value="missing.obj"/><boolean name="face_normals" value="true"/></shape>
  <shape type="ply"><string name="filename" value="missing.ply"/></shape>
  <include filename="missing.xml"/>
</scene>
