<net>
<edge id="e" from="a" to="nowhere"><lane id="e_0" speed="10" length="10"/></edge>
<junction id="a" x="0" y="0"/>
</net>
