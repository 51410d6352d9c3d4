<world><>
<group><transform><rotate angle="90" x="1"/></transform>></group></world>