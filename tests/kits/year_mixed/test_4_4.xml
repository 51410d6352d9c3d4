<world>
    <window width="512" height="512" />
    <camera>
        <position x="3" y="2" z="4" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <lights>
        <light type="point" posx="3" posy="4" posz="2" />
    </lights>
    <group>
        <transform>
            <rotate angle=-90 x="1" y="0" z="0" />
        </transform>
        <models>
            <model file="cone.3d" /> <!-- generator cone 1 2 12 3 cone.3d -->
        </models>
    </group>
</world>
