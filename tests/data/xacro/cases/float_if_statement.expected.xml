
<robot>
    <b />
</robot>