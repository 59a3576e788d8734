
<robot>
    <b /><c />
</robot>