<!-- The taxi type for fleetplay's SUMO scenarios: vClass taxi with a taxi device, so SUMO's
     own taxi outputs (tripinfo, device.taxi.*) stay available. -->
<additional>
    <vType id="fleetplay_taxi" vClass="taxi" personCapacity="4">
        <param key="has.taxi.device" value="true"/>
    </vType>
</additional>
