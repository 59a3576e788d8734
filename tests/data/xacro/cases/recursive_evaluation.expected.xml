
<robot>
  <a doubled="84"/>
</robot>