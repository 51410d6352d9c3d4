<scene>
  <lights>
    <light type="POINT" x="0" y="1" z="0" attenuation="CUBIC"/>
  </lights>
</scene>
