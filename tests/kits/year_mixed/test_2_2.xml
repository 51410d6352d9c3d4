<world>
    <window width="512" height="512" />
    <camera>
        <position x="4" y="2" z="3" />
        <lookAt x="0" y="0" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="1000" />
    </camera>
    <group>
        <transform>
            <translate x="0" y="0.5" z="0" />
        </transform>
        <models>
            <model file="..\models\cylinder.3d" /> <!-- generator cylinder 1 2 10 2 ../models/cylinder.3d -->
        </models>
    </group>
</world>
