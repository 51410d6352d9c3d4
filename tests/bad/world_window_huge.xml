<world>
  <window width="512" height="100000"/>
</world>
