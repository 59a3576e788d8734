
<robot>
  <answer d="42"/>
</robot>