<world>
    <window width="512" height="512" />
    <camera>
        <position x="2" y="2" z="3" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <models>
            <model file="sphere.3d" /> <!-- generator sphere 1 8 8 sphere.3d -->
    </group>
</world>
