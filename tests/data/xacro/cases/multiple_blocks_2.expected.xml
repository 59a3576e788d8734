<a>
<block2/>
<block1/>
</a>