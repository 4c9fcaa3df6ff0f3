<routes>
    <vType id="taxi" vClass="taxi"><param key="has.taxi.device" value="true"/></vType>
    <trip id="taxi_0" type="taxi" depart="0" from="69" to="69" line="taxi"><stop lane="69_0" triggered="person"/></trip>
    <trip id="taxi_1" type="taxi" depart="0" from="133" to="133" line="taxi"><stop lane="133_0" triggered="person"/></trip>
    <trip id="taxi_2" type="taxi" depart="0" from="109[0]" to="109[0]" line="taxi"><stop lane="109[0]_0" triggered="person"/></trip>
    <trip id="taxi_3" type="taxi" depart="0" from="9" to="9" line="taxi"><stop lane="9_0" triggered="person"/></trip>
    <trip id="taxi_4" type="taxi" depart="0" from="189[1][0]+20000" to="189[1][0]+20000" line="taxi"><stop lane="189[1][0]+20000_1" triggered="person"/></trip>
    <trip id="taxi_5" type="taxi" depart="0" from="180" to="180" line="taxi"><stop lane="180_0" triggered="person"/></trip>
</routes>
