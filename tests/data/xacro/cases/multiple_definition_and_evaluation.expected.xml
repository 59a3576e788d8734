
<robot>
  <answer b="42 42 42"/>
</robot>