
<robot>
    <d />
</robot>