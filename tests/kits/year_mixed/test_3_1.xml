<world>
    <camera>
        <position x="3" y="4" z="2" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="cone.3d" /> <!-- generator cone 1 2 10 3 cone.3d -->
        </models>
    </group>
</world>
