<net>
<edge id="a0b0" from="a0" to="b0"><lane id="xa0" speed="10" length="10"/></edge>
<edge id="b0a0" from="b0" to="a0"><lane id="ya0" speed="10" length="10"/></edge>
<junction id="a0" x="0" y="0"/><junction id="b0" x="10" y="0"/>
<edge id="a1b1" from="a1" to="b1"><lane id="xa1" speed="10" length="10"/></edge>
<edge id="b1a1" from="b1" to="a1"><lane id="ya1" speed="10" length="10"/></edge>
<junction id="a1" x="1000" y="0"/><junction id="b1" x="1010" y="0"/>
<edge id="a2b2" from="a2" to="b2"><lane id="xa2" speed="10" length="10"/></edge>
<edge id="b2a2" from="b2" to="a2"><lane id="ya2" speed="10" length="10"/></edge>
<junction id="a2" x="2000" y="0"/><junction id="b2" x="2010" y="0"/>
</net>
