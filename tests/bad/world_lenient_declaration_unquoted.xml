

<?xml version="1.0"?>
<world>
  <group>
    <models><model file=ok/tri.3d /></models>
  </group>
</world>
