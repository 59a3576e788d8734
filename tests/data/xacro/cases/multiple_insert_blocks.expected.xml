<a>
  <a_block />
  <a_block />
</a>