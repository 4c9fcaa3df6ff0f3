<routes>
    <vType id="taxi" vClass="taxi"><param key="has.taxi.device" value="true"/></vType>
    <trip id="taxi_0" type="taxi" depart="0" from="a188" to="a188" line="taxi"><stop lane="a188_0" triggered="person"/></trip>
    <trip id="taxi_1" type="taxi" depart="0" from="a11" to="a11" line="taxi"><stop lane="a11_0" triggered="person"/></trip>
    <trip id="taxi_2" type="taxi" depart="0" from="a57[1]" to="a57[1]" line="taxi"><stop lane="a57[1]_0" triggered="person"/></trip>
    <trip id="taxi_3" type="taxi" depart="0" from="a42" to="a42" line="taxi"><stop lane="a42_0" triggered="person"/></trip>
    <trip id="taxi_4" type="taxi" depart="0" from="a37" to="a37" line="taxi"><stop lane="a37_0" triggered="person"/></trip>
    <trip id="taxi_5" type="taxi" depart="0" from="a1b" to="a1b" line="taxi"><stop lane="a1b_0" triggered="person"/></trip>
    <trip id="taxi_6" type="taxi" depart="0" from="a181" to="a181" line="taxi"><stop lane="a181_0" triggered="person"/></trip>
    <trip id="taxi_7" type="taxi" depart="0" from="b49[0]" to="b49[0]" line="taxi"><stop lane="b49[0]_0" triggered="person"/></trip>
    <trip id="taxi_8" type="taxi" depart="0" from="a17" to="a17" line="taxi"><stop lane="a17_0" triggered="person"/></trip>
    <trip id="taxi_9" type="taxi" depart="0" from="b97" to="b97" line="taxi"><stop lane="b97_0" triggered="person"/></trip>
</routes>
