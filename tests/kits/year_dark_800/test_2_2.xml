<world>
    <window width="800" height="800" />
    <camera>
        <position x="3" y="3" z="3" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="torus.3d" /> <!-- generator torus 1 0.4 12 8 torus.3d -->
        </models>
    </group>
</world>
