<net>
<edge id="e" from="a" to="b"><lane id="e_0" speed="2" length="10" allow="pedestrian"/></edge>
<junction id="a" x="0" y="0"/><junction id="b" x="10" y="0"/>
</net>
