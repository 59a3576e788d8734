<a>
<block1/>
<block2/>
</a>