<?xml version="1.0" encoding="UTF-8"?>
<!-- sumo-gui view settings for fleetplay runs (fleetplay run with its gui option passes them): taxis and
     waiting persons drawn large enough to see at the zoom that fits the net. Taxis are
     coloured by the controller through TraCI: green driving empty, grey parked empty, orange
     on the way to a pickup, red carrying a passenger; persons keep SUMO's colour. -->
<viewsettings>
    <scheme name="fleetplay">
        <background backgroundColor="240,240,230" showGrid="0"/>
        <vehicles vehicleMode="0" vehicleQuality="2" vehicle_minSize="1.00" vehicle_exaggeration="6.00" vehicle_constantSize="0" showBlinker="0"/>
        <persons personMode="0" personQuality="2" person_minSize="1.00" person_exaggeration="25.00" person_constantSize="0"/>
    </scheme>
</viewsettings>
