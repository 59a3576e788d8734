
<a>
  <a prop="0.2"/>
</a>