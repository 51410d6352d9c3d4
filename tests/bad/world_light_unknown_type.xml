<world>
  <lights>
    <light type="laser" posx="0" posy="1" posz="0"/>
  </lights>
</world>
