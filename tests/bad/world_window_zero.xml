<world>
  <window width="0" height="512"/>
</world>
