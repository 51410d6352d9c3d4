<?xml version="1.0"?>
<universe>
  <group/>
</universe>
