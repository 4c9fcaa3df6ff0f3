<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:25:17 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="nets/downtown.nod.xml"/>
        <edge-files value="nets/downtown.edg.xml"/>
    </input>

    <output>
        <output-file value="nets/downtown.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <tls_building>
        <tls.guess value="false"/>
    </tls_building>

    <pedestrian>
        <sidewalks.guess value="false"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,500.00" origBoundary="0.00,0.00,600.00,500.00" projParameter="!"/>

    <edge id=":n0_0_0" function="internal">
        <lane id=":n0_0_0_0" index="0" speed="6.08" length="7.74" shape="-1.60,3.20 -1.30,1.10 -0.40,-0.40 1.10,-1.30 3.20,-1.60"/>
    </edge>
    <edge id=":n0_0_1" function="internal">
        <lane id=":n0_0_1_0" index="0" speed="3.90" length="2.58" shape="3.20,1.60 2.50,1.70 2.00,2.00 1.70,2.50 1.60,3.20"/>
    </edge>
    <edge id=":n0_1_0" function="internal">
        <lane id=":n0_1_0_0" index="0" speed="6.51" length="9.03" shape="98.40,7.20 98.05,4.75 97.00,3.00 95.25,1.95 92.80,1.60"/>
    </edge>
    <edge id=":n0_1_1" function="internal">
        <lane id=":n0_1_1_0" index="0" speed="8.00" length="14.19" shape="98.40,7.20 98.95,3.35 100.60,0.60 103.35,-1.05 107.20,-1.60"/>
    </edge>
    <edge id=":n0_1_2" function="internal">
        <lane id=":n0_1_2_0" index="0" speed="3.65" length="4.67" shape="98.40,7.20 99.20,6.00 100.00,5.60 100.80,6.00 101.60,7.20"/>
    </edge>
    <edge id=":n0_1_3" function="internal">
        <lane id=":n0_1_3_0" index="0" speed="6.51" length="9.03" shape="107.20,1.60 104.75,1.95 103.00,3.00 101.95,4.75 101.60,7.20"/>
    </edge>
    <edge id=":n0_1_4" function="internal">
        <lane id=":n0_1_4_0" index="0" speed="13.89" length="14.40" shape="107.20,1.60 92.80,1.60"/>
    </edge>
    <edge id=":n0_1_5" function="internal">
        <lane id=":n0_1_5_0" index="0" speed="3.65" length="1.44" shape="107.20,1.60 106.00,0.80"/>
    </edge>
    <edge id=":n0_1_9" function="internal">
        <lane id=":n0_1_9_0" index="0" speed="3.65" length="3.23" shape="106.00,0.80 105.60,0.00 106.00,-0.80 107.20,-1.60"/>
    </edge>
    <edge id=":n0_1_6" function="internal">
        <lane id=":n0_1_6_0" index="0" speed="13.89" length="14.40" shape="92.80,-1.60 107.20,-1.60"/>
    </edge>
    <edge id=":n0_1_7" function="internal">
        <lane id=":n0_1_7_0" index="0" speed="8.00" length="4.07" shape="92.80,-1.60 96.65,-1.05 96.80,-0.96"/>
    </edge>
    <edge id=":n0_1_8" function="internal">
        <lane id=":n0_1_8_0" index="0" speed="3.65" length="1.44" shape="92.80,-1.60 94.00,-0.80"/>
    </edge>
    <edge id=":n0_1_10" function="internal">
        <lane id=":n0_1_10_0" index="0" speed="8.00" length="10.13" shape="96.80,-0.96 99.40,0.60 101.05,3.35 101.60,7.20"/>
    </edge>
    <edge id=":n0_1_11" function="internal">
        <lane id=":n0_1_11_0" index="0" speed="3.65" length="3.23" shape="94.00,-0.80 94.40,0.00 94.00,0.80 92.80,1.60"/>
    </edge>
    <edge id=":n0_2_0" function="internal">
        <lane id=":n0_2_0_0" index="0" speed="6.51" length="9.03" shape="198.40,7.20 198.05,4.75 197.00,3.00 195.25,1.95 192.80,1.60"/>
    </edge>
    <edge id=":n0_2_1" function="internal">
        <lane id=":n0_2_1_0" index="0" speed="8.00" length="14.19" shape="198.40,7.20 198.95,3.35 200.60,0.60 203.35,-1.05 207.20,-1.60"/>
    </edge>
    <edge id=":n0_2_2" function="internal">
        <lane id=":n0_2_2_0" index="0" speed="3.65" length="4.67" shape="198.40,7.20 199.20,6.00 200.00,5.60 200.80,6.00 201.60,7.20"/>
    </edge>
    <edge id=":n0_2_3" function="internal">
        <lane id=":n0_2_3_0" index="0" speed="6.51" length="9.03" shape="207.20,1.60 204.75,1.95 203.00,3.00 201.95,4.75 201.60,7.20"/>
    </edge>
    <edge id=":n0_2_4" function="internal">
        <lane id=":n0_2_4_0" index="0" speed="13.89" length="14.40" shape="207.20,1.60 192.80,1.60"/>
    </edge>
    <edge id=":n0_2_5" function="internal">
        <lane id=":n0_2_5_0" index="0" speed="3.65" length="1.44" shape="207.20,1.60 206.00,0.80"/>
    </edge>
    <edge id=":n0_2_9" function="internal">
        <lane id=":n0_2_9_0" index="0" speed="3.65" length="3.23" shape="206.00,0.80 205.60,0.00 206.00,-0.80 207.20,-1.60"/>
    </edge>
    <edge id=":n0_2_6" function="internal">
        <lane id=":n0_2_6_0" index="0" speed="13.89" length="14.40" shape="192.80,-1.60 207.20,-1.60"/>
    </edge>
    <edge id=":n0_2_7" function="internal">
        <lane id=":n0_2_7_0" index="0" speed="8.00" length="4.07" shape="192.80,-1.60 196.65,-1.05 196.80,-0.96"/>
    </edge>
    <edge id=":n0_2_8" function="internal">
        <lane id=":n0_2_8_0" index="0" speed="3.65" length="1.44" shape="192.80,-1.60 194.00,-0.80"/>
    </edge>
    <edge id=":n0_2_10" function="internal">
        <lane id=":n0_2_10_0" index="0" speed="8.00" length="10.13" shape="196.80,-0.96 199.40,0.60 201.05,3.35 201.60,7.20"/>
    </edge>
    <edge id=":n0_2_11" function="internal">
        <lane id=":n0_2_11_0" index="0" speed="3.65" length="3.23" shape="194.00,-0.80 194.40,0.00 194.00,0.80 192.80,1.60"/>
    </edge>
    <edge id=":n0_3_0" function="internal">
        <lane id=":n0_3_0_0" index="0" speed="6.51" length="9.03" shape="307.20,1.60 304.75,1.95 303.00,3.00 301.95,4.75 301.60,7.20"/>
    </edge>
    <edge id=":n0_3_1" function="internal">
        <lane id=":n0_3_1_0" index="0" speed="13.89" length="11.20" shape="307.20,1.60 296.00,1.60"/>
    </edge>
    <edge id=":n0_3_2" function="internal">
        <lane id=":n0_3_2_0" index="0" speed="3.65" length="1.44" shape="307.20,1.60 306.00,0.80"/>
    </edge>
    <edge id=":n0_3_6" function="internal">
        <lane id=":n0_3_6_0" index="0" speed="3.65" length="3.23" shape="306.00,0.80 305.60,0.00 306.00,-0.80 307.20,-1.60"/>
    </edge>
    <edge id=":n0_3_3" function="internal">
        <lane id=":n0_3_3_0" index="0" speed="13.89" length="11.20" shape="296.00,-1.60 307.20,-1.60"/>
    </edge>
    <edge id=":n0_3_4" function="internal">
        <lane id=":n0_3_4_0" index="0" speed="7.33" length="2.51" shape="296.00,-1.60 298.45,-1.05"/>
    </edge>
    <edge id=":n0_3_5" function="internal">
        <lane id=":n0_3_5_0" index="0" speed="3.65" length="1.44" shape="296.00,-1.60 297.20,-0.80"/>
    </edge>
    <edge id=":n0_3_7" function="internal">
        <lane id=":n0_3_7_0" index="0" speed="7.33" length="9.21" shape="298.45,-1.05 300.20,0.60 301.25,3.35 301.60,7.20"/>
    </edge>
    <edge id=":n0_3_8" function="internal">
        <lane id=":n0_3_8_0" index="0" speed="3.65" length="3.23" shape="297.20,-0.80 297.60,0.00 297.20,0.80 296.00,1.60"/>
    </edge>
    <edge id=":n0_4_0" function="internal">
        <lane id=":n0_4_0_0" index="0" speed="6.51" length="9.03" shape="398.40,7.20 398.05,4.75 397.00,3.00 395.25,1.95 392.80,1.60"/>
    </edge>
    <edge id=":n0_4_1" function="internal">
        <lane id=":n0_4_1_0" index="0" speed="8.00" length="14.19" shape="398.40,7.20 398.95,3.35 400.60,0.60 403.35,-1.05 407.20,-1.60"/>
    </edge>
    <edge id=":n0_4_2" function="internal">
        <lane id=":n0_4_2_0" index="0" speed="3.65" length="4.67" shape="398.40,7.20 399.20,6.00 400.00,5.60 400.80,6.00 401.60,7.20"/>
    </edge>
    <edge id=":n0_4_3" function="internal">
        <lane id=":n0_4_3_0" index="0" speed="6.51" length="9.03" shape="407.20,1.60 404.75,1.95 403.00,3.00 401.95,4.75 401.60,7.20"/>
    </edge>
    <edge id=":n0_4_4" function="internal">
        <lane id=":n0_4_4_0" index="0" speed="13.89" length="14.40" shape="407.20,1.60 392.80,1.60"/>
    </edge>
    <edge id=":n0_4_5" function="internal">
        <lane id=":n0_4_5_0" index="0" speed="3.65" length="1.44" shape="407.20,1.60 406.00,0.80"/>
    </edge>
    <edge id=":n0_4_9" function="internal">
        <lane id=":n0_4_9_0" index="0" speed="3.65" length="3.23" shape="406.00,0.80 405.60,0.00 406.00,-0.80 407.20,-1.60"/>
    </edge>
    <edge id=":n0_4_6" function="internal">
        <lane id=":n0_4_6_0" index="0" speed="13.89" length="14.40" shape="392.80,-1.60 407.20,-1.60"/>
    </edge>
    <edge id=":n0_4_7" function="internal">
        <lane id=":n0_4_7_0" index="0" speed="8.00" length="4.07" shape="392.80,-1.60 396.65,-1.05 396.80,-0.96"/>
    </edge>
    <edge id=":n0_4_8" function="internal">
        <lane id=":n0_4_8_0" index="0" speed="3.65" length="1.44" shape="392.80,-1.60 394.00,-0.80"/>
    </edge>
    <edge id=":n0_4_10" function="internal">
        <lane id=":n0_4_10_0" index="0" speed="8.00" length="10.13" shape="396.80,-0.96 399.40,0.60 401.05,3.35 401.60,7.20"/>
    </edge>
    <edge id=":n0_4_11" function="internal">
        <lane id=":n0_4_11_0" index="0" speed="3.65" length="3.23" shape="394.00,-0.80 394.40,0.00 394.00,0.80 392.80,1.60"/>
    </edge>
    <edge id=":n0_5_0" function="internal">
        <lane id=":n0_5_0_0" index="0" speed="6.51" length="9.03" shape="498.40,7.20 498.05,4.75 497.00,3.00 495.25,1.95 492.80,1.60"/>
    </edge>
    <edge id=":n0_5_1" function="internal">
        <lane id=":n0_5_1_0" index="0" speed="8.00" length="14.19" shape="498.40,7.20 498.95,3.35 500.60,0.60 503.35,-1.05 507.20,-1.60"/>
    </edge>
    <edge id=":n0_5_2" function="internal">
        <lane id=":n0_5_2_0" index="0" speed="3.65" length="4.67" shape="498.40,7.20 499.20,6.00 500.00,5.60 500.80,6.00 501.60,7.20"/>
    </edge>
    <edge id=":n0_5_3" function="internal">
        <lane id=":n0_5_3_0" index="0" speed="6.51" length="9.03" shape="507.20,1.60 504.75,1.95 503.00,3.00 501.95,4.75 501.60,7.20"/>
    </edge>
    <edge id=":n0_5_4" function="internal">
        <lane id=":n0_5_4_0" index="0" speed="13.89" length="14.40" shape="507.20,1.60 492.80,1.60"/>
    </edge>
    <edge id=":n0_5_5" function="internal">
        <lane id=":n0_5_5_0" index="0" speed="3.65" length="1.44" shape="507.20,1.60 506.00,0.80"/>
    </edge>
    <edge id=":n0_5_9" function="internal">
        <lane id=":n0_5_9_0" index="0" speed="3.65" length="3.23" shape="506.00,0.80 505.60,0.00 506.00,-0.80 507.20,-1.60"/>
    </edge>
    <edge id=":n0_5_6" function="internal">
        <lane id=":n0_5_6_0" index="0" speed="13.89" length="14.40" shape="492.80,-1.60 507.20,-1.60"/>
    </edge>
    <edge id=":n0_5_7" function="internal">
        <lane id=":n0_5_7_0" index="0" speed="8.00" length="4.07" shape="492.80,-1.60 496.65,-1.05 496.80,-0.96"/>
    </edge>
    <edge id=":n0_5_8" function="internal">
        <lane id=":n0_5_8_0" index="0" speed="3.65" length="1.44" shape="492.80,-1.60 494.00,-0.80"/>
    </edge>
    <edge id=":n0_5_10" function="internal">
        <lane id=":n0_5_10_0" index="0" speed="8.00" length="10.13" shape="496.80,-0.96 499.40,0.60 501.05,3.35 501.60,7.20"/>
    </edge>
    <edge id=":n0_5_11" function="internal">
        <lane id=":n0_5_11_0" index="0" speed="3.65" length="3.23" shape="494.00,-0.80 494.40,0.00 494.00,0.80 492.80,1.60"/>
    </edge>
    <edge id=":n0_6_0" function="internal">
        <lane id=":n0_6_0_0" index="0" speed="3.90" length="2.58" shape="598.40,3.20 598.30,2.50 598.00,2.00 597.50,1.70 596.80,1.60"/>
    </edge>
    <edge id=":n0_6_1" function="internal">
        <lane id=":n0_6_1_0" index="0" speed="6.08" length="7.74" shape="596.80,-1.60 598.90,-1.30 600.40,-0.40 601.30,1.10 601.60,3.20"/>
    </edge>
    <edge id=":n1_0_0" function="internal">
        <lane id=":n1_0_0_0" index="0" speed="13.89" length="11.20" shape="-1.60,104.00 -1.60,92.80"/>
    </edge>
    <edge id=":n1_0_1" function="internal">
        <lane id=":n1_0_1_0" index="0" speed="7.33" length="2.51" shape="-1.60,104.00 -1.05,101.55"/>
    </edge>
    <edge id=":n1_0_2" function="internal">
        <lane id=":n1_0_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,104.00 -0.80,102.80"/>
    </edge>
    <edge id=":n1_0_6" function="internal">
        <lane id=":n1_0_6_0" index="0" speed="7.33" length="9.21" shape="-1.05,101.55 0.60,99.80 3.35,98.75 7.20,98.40"/>
    </edge>
    <edge id=":n1_0_7" function="internal">
        <lane id=":n1_0_7_0" index="0" speed="3.65" length="3.23" shape="-0.80,102.80 0.00,102.40 0.80,102.80 1.60,104.00"/>
    </edge>
    <edge id=":n1_0_3" function="internal">
        <lane id=":n1_0_3_0" index="0" speed="6.51" length="9.03" shape="1.60,92.80 1.95,95.25 3.00,97.00 4.75,98.05 7.20,98.40"/>
    </edge>
    <edge id=":n1_0_4" function="internal">
        <lane id=":n1_0_4_0" index="0" speed="13.89" length="11.20" shape="1.60,92.80 1.60,104.00"/>
    </edge>
    <edge id=":n1_0_5" function="internal">
        <lane id=":n1_0_5_0" index="0" speed="3.65" length="1.44" shape="1.60,92.80 0.80,94.00"/>
    </edge>
    <edge id=":n1_0_8" function="internal">
        <lane id=":n1_0_8_0" index="0" speed="3.65" length="3.23" shape="0.80,94.00 0.00,94.40 -0.80,94.00 -1.60,92.80"/>
    </edge>
    <edge id=":n1_1_0" function="internal">
        <lane id=":n1_1_0_0" index="0" speed="13.89" length="11.20" shape="98.40,104.00 98.40,92.80"/>
    </edge>
    <edge id=":n1_1_1" function="internal">
        <lane id=":n1_1_1_0" index="0" speed="7.33" length="2.51" shape="98.40,104.00 98.95,101.55"/>
    </edge>
    <edge id=":n1_1_2" function="internal">
        <lane id=":n1_1_2_0" index="0" speed="3.65" length="1.44" shape="98.40,104.00 99.20,102.80"/>
    </edge>
    <edge id=":n1_1_9" function="internal">
        <lane id=":n1_1_9_0" index="0" speed="7.33" length="9.21" shape="98.95,101.55 100.60,99.80 103.35,98.75 107.20,98.40"/>
    </edge>
    <edge id=":n1_1_10" function="internal">
        <lane id=":n1_1_10_0" index="0" speed="3.65" length="3.23" shape="99.20,102.80 100.00,102.40 100.80,102.80 101.60,104.00"/>
    </edge>
    <edge id=":n1_1_3" function="internal">
        <lane id=":n1_1_3_0" index="0" speed="6.51" length="9.03" shape="101.60,92.80 101.95,95.25 103.00,97.00 104.75,98.05 107.20,98.40"/>
    </edge>
    <edge id=":n1_1_4" function="internal">
        <lane id=":n1_1_4_0" index="0" speed="13.89" length="11.20" shape="101.60,92.80 101.60,104.00"/>
    </edge>
    <edge id=":n1_1_5" function="internal">
        <lane id=":n1_1_5_0" index="0" speed="3.65" length="1.44" shape="101.60,92.80 100.80,94.00"/>
    </edge>
    <edge id=":n1_1_11" function="internal">
        <lane id=":n1_1_11_0" index="0" speed="3.65" length="3.23" shape="100.80,94.00 100.00,94.40 99.20,94.00 98.40,92.80"/>
    </edge>
    <edge id=":n1_1_6" function="internal">
        <lane id=":n1_1_6_0" index="0" speed="6.51" length="9.03" shape="92.80,98.40 95.25,98.05 97.00,97.00 98.05,95.25 98.40,92.80"/>
    </edge>
    <edge id=":n1_1_7" function="internal">
        <lane id=":n1_1_7_0" index="0" speed="13.89" length="14.40" shape="92.80,98.40 107.20,98.40"/>
    </edge>
    <edge id=":n1_1_8" function="internal">
        <lane id=":n1_1_8_0" index="0" speed="7.33" length="11.73" shape="92.80,98.40 96.65,98.75 99.40,99.80 101.05,101.55 101.60,104.00"/>
    </edge>
    <edge id=":n1_2_0" function="internal">
        <lane id=":n1_2_0_0" index="0" speed="13.89" length="11.20" shape="198.40,104.00 198.40,92.80"/>
    </edge>
    <edge id=":n1_2_1" function="internal">
        <lane id=":n1_2_1_0" index="0" speed="7.33" length="2.51" shape="198.40,104.00 198.95,101.55"/>
    </edge>
    <edge id=":n1_2_2" function="internal">
        <lane id=":n1_2_2_0" index="0" speed="3.65" length="1.44" shape="198.40,104.00 199.20,102.80"/>
    </edge>
    <edge id=":n1_2_9" function="internal">
        <lane id=":n1_2_9_0" index="0" speed="7.33" length="9.21" shape="198.95,101.55 200.60,99.80 203.35,98.75 207.20,98.40"/>
    </edge>
    <edge id=":n1_2_10" function="internal">
        <lane id=":n1_2_10_0" index="0" speed="3.65" length="3.23" shape="199.20,102.80 200.00,102.40 200.80,102.80 201.60,104.00"/>
    </edge>
    <edge id=":n1_2_3" function="internal">
        <lane id=":n1_2_3_0" index="0" speed="6.51" length="9.03" shape="201.60,92.80 201.95,95.25 203.00,97.00 204.75,98.05 207.20,98.40"/>
    </edge>
    <edge id=":n1_2_4" function="internal">
        <lane id=":n1_2_4_0" index="0" speed="13.89" length="11.20" shape="201.60,92.80 201.60,104.00"/>
    </edge>
    <edge id=":n1_2_5" function="internal">
        <lane id=":n1_2_5_0" index="0" speed="3.65" length="1.44" shape="201.60,92.80 200.80,94.00"/>
    </edge>
    <edge id=":n1_2_11" function="internal">
        <lane id=":n1_2_11_0" index="0" speed="3.65" length="3.23" shape="200.80,94.00 200.00,94.40 199.20,94.00 198.40,92.80"/>
    </edge>
    <edge id=":n1_2_6" function="internal">
        <lane id=":n1_2_6_0" index="0" speed="6.51" length="9.03" shape="192.80,98.40 195.25,98.05 197.00,97.00 198.05,95.25 198.40,92.80"/>
    </edge>
    <edge id=":n1_2_7" function="internal">
        <lane id=":n1_2_7_0" index="0" speed="13.89" length="14.40" shape="192.80,98.40 207.20,98.40"/>
    </edge>
    <edge id=":n1_2_8" function="internal">
        <lane id=":n1_2_8_0" index="0" speed="7.33" length="11.73" shape="192.80,98.40 196.65,98.75 199.40,99.80 201.05,101.55 201.60,104.00"/>
    </edge>
    <edge id=":n1_3_0" function="internal">
        <lane id=":n1_3_0_0" index="0" speed="6.51" length="9.03" shape="301.60,92.80 301.95,95.25 303.00,97.00 304.75,98.05 307.20,98.40"/>
    </edge>
    <edge id=":n1_3_1" function="internal">
        <lane id=":n1_3_1_0" index="0" speed="13.89" length="11.20" shape="301.60,92.80 301.60,104.00"/>
    </edge>
    <edge id=":n1_3_2" function="internal">
        <lane id=":n1_3_2_0" index="0" speed="13.89" length="11.20" shape="296.00,98.40 307.20,98.40"/>
    </edge>
    <edge id=":n1_3_3" function="internal">
        <lane id=":n1_3_3_0" index="0" speed="6.51" length="4.11" shape="296.00,98.40 298.45,98.75 299.85,99.59"/>
    </edge>
    <edge id=":n1_3_4" function="internal">
        <lane id=":n1_3_4_0" index="0" speed="6.51" length="4.93" shape="299.85,99.59 300.20,99.80 301.25,101.55 301.60,104.00"/>
    </edge>
    <edge id=":n1_4_0" function="internal">
        <lane id=":n1_4_0_0" index="0" speed="13.89" length="11.20" shape="398.40,104.00 398.40,92.80"/>
    </edge>
    <edge id=":n1_4_1" function="internal">
        <lane id=":n1_4_1_0" index="0" speed="7.33" length="2.51" shape="398.40,104.00 398.95,101.55"/>
    </edge>
    <edge id=":n1_4_2" function="internal">
        <lane id=":n1_4_2_0" index="0" speed="3.65" length="1.44" shape="398.40,104.00 399.20,102.80"/>
    </edge>
    <edge id=":n1_4_9" function="internal">
        <lane id=":n1_4_9_0" index="0" speed="7.33" length="9.21" shape="398.95,101.55 400.60,99.80 403.35,98.75 407.20,98.40"/>
    </edge>
    <edge id=":n1_4_10" function="internal">
        <lane id=":n1_4_10_0" index="0" speed="3.65" length="3.23" shape="399.20,102.80 400.00,102.40 400.80,102.80 401.60,104.00"/>
    </edge>
    <edge id=":n1_4_3" function="internal">
        <lane id=":n1_4_3_0" index="0" speed="6.51" length="9.03" shape="401.60,92.80 401.95,95.25 403.00,97.00 404.75,98.05 407.20,98.40"/>
    </edge>
    <edge id=":n1_4_4" function="internal">
        <lane id=":n1_4_4_0" index="0" speed="13.89" length="11.20" shape="401.60,92.80 401.60,104.00"/>
    </edge>
    <edge id=":n1_4_5" function="internal">
        <lane id=":n1_4_5_0" index="0" speed="3.65" length="1.44" shape="401.60,92.80 400.80,94.00"/>
    </edge>
    <edge id=":n1_4_11" function="internal">
        <lane id=":n1_4_11_0" index="0" speed="3.65" length="3.23" shape="400.80,94.00 400.00,94.40 399.20,94.00 398.40,92.80"/>
    </edge>
    <edge id=":n1_4_6" function="internal">
        <lane id=":n1_4_6_0" index="0" speed="6.51" length="9.03" shape="392.80,98.40 395.25,98.05 397.00,97.00 398.05,95.25 398.40,92.80"/>
    </edge>
    <edge id=":n1_4_7" function="internal">
        <lane id=":n1_4_7_0" index="0" speed="13.89" length="14.40" shape="392.80,98.40 407.20,98.40"/>
    </edge>
    <edge id=":n1_4_8" function="internal">
        <lane id=":n1_4_8_0" index="0" speed="7.33" length="11.73" shape="392.80,98.40 396.65,98.75 399.40,99.80 401.05,101.55 401.60,104.00"/>
    </edge>
    <edge id=":n1_5_0" function="internal">
        <lane id=":n1_5_0_0" index="0" speed="13.89" length="11.20" shape="498.40,104.00 498.40,92.80"/>
    </edge>
    <edge id=":n1_5_1" function="internal">
        <lane id=":n1_5_1_0" index="0" speed="7.33" length="2.51" shape="498.40,104.00 498.95,101.55"/>
    </edge>
    <edge id=":n1_5_2" function="internal">
        <lane id=":n1_5_2_0" index="0" speed="3.65" length="1.44" shape="498.40,104.00 499.20,102.80"/>
    </edge>
    <edge id=":n1_5_9" function="internal">
        <lane id=":n1_5_9_0" index="0" speed="7.33" length="9.21" shape="498.95,101.55 500.60,99.80 503.35,98.75 507.20,98.40"/>
    </edge>
    <edge id=":n1_5_10" function="internal">
        <lane id=":n1_5_10_0" index="0" speed="3.65" length="3.23" shape="499.20,102.80 500.00,102.40 500.80,102.80 501.60,104.00"/>
    </edge>
    <edge id=":n1_5_3" function="internal">
        <lane id=":n1_5_3_0" index="0" speed="6.51" length="9.03" shape="501.60,92.80 501.95,95.25 503.00,97.00 504.75,98.05 507.20,98.40"/>
    </edge>
    <edge id=":n1_5_4" function="internal">
        <lane id=":n1_5_4_0" index="0" speed="13.89" length="11.20" shape="501.60,92.80 501.60,104.00"/>
    </edge>
    <edge id=":n1_5_5" function="internal">
        <lane id=":n1_5_5_0" index="0" speed="3.65" length="1.44" shape="501.60,92.80 500.80,94.00"/>
    </edge>
    <edge id=":n1_5_11" function="internal">
        <lane id=":n1_5_11_0" index="0" speed="3.65" length="3.23" shape="500.80,94.00 500.00,94.40 499.20,94.00 498.40,92.80"/>
    </edge>
    <edge id=":n1_5_6" function="internal">
        <lane id=":n1_5_6_0" index="0" speed="6.51" length="9.03" shape="492.80,98.40 495.25,98.05 497.00,97.00 498.05,95.25 498.40,92.80"/>
    </edge>
    <edge id=":n1_5_7" function="internal">
        <lane id=":n1_5_7_0" index="0" speed="13.89" length="14.40" shape="492.80,98.40 507.20,98.40"/>
    </edge>
    <edge id=":n1_5_8" function="internal">
        <lane id=":n1_5_8_0" index="0" speed="7.33" length="11.73" shape="492.80,98.40 496.65,98.75 499.40,99.80 501.05,101.55 501.60,104.00"/>
    </edge>
    <edge id=":n1_6_0" function="internal">
        <lane id=":n1_6_0_0" index="0" speed="13.89" length="11.20" shape="598.40,104.00 598.40,92.80"/>
    </edge>
    <edge id=":n1_6_1" function="internal">
        <lane id=":n1_6_1_0" index="0" speed="3.65" length="1.44" shape="598.40,104.00 599.20,102.80"/>
    </edge>
    <edge id=":n1_6_6" function="internal">
        <lane id=":n1_6_6_0" index="0" speed="3.65" length="3.23" shape="599.20,102.80 600.00,102.40 600.80,102.80 601.60,104.00"/>
    </edge>
    <edge id=":n1_6_2" function="internal">
        <lane id=":n1_6_2_0" index="0" speed="13.89" length="11.20" shape="601.60,92.80 601.60,104.00"/>
    </edge>
    <edge id=":n1_6_3" function="internal">
        <lane id=":n1_6_3_0" index="0" speed="3.65" length="1.44" shape="601.60,92.80 600.80,94.00"/>
    </edge>
    <edge id=":n1_6_7" function="internal">
        <lane id=":n1_6_7_0" index="0" speed="3.65" length="3.23" shape="600.80,94.00 600.00,94.40 599.20,94.00 598.40,92.80"/>
    </edge>
    <edge id=":n1_6_4" function="internal">
        <lane id=":n1_6_4_0" index="0" speed="6.51" length="9.03" shape="592.80,98.40 595.25,98.05 597.00,97.00 598.05,95.25 598.40,92.80"/>
    </edge>
    <edge id=":n1_6_5" function="internal">
        <lane id=":n1_6_5_0" index="0" speed="7.33" length="11.73" shape="592.80,98.40 596.65,98.75 599.40,99.80 601.05,101.55 601.60,104.00"/>
    </edge>
    <edge id=":n2_0_0" function="internal">
        <lane id=":n2_0_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,207.20 -1.60,192.80"/>
    </edge>
    <edge id=":n2_0_1" function="internal">
        <lane id=":n2_0_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,207.20 -1.05,203.35 -0.96,203.20"/>
    </edge>
    <edge id=":n2_0_2" function="internal">
        <lane id=":n2_0_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,207.20 -0.80,206.00"/>
    </edge>
    <edge id=":n2_0_9" function="internal">
        <lane id=":n2_0_9_0" index="0" speed="8.00" length="10.13" shape="-0.96,203.20 0.60,200.60 3.35,198.95 7.20,198.40"/>
    </edge>
    <edge id=":n2_0_10" function="internal">
        <lane id=":n2_0_10_0" index="0" speed="3.65" length="3.23" shape="-0.80,206.00 0.00,205.60 0.80,206.00 1.60,207.20"/>
    </edge>
    <edge id=":n2_0_3" function="internal">
        <lane id=":n2_0_3_0" index="0" speed="6.51" length="9.03" shape="7.20,201.60 4.75,201.95 3.00,203.00 1.95,204.75 1.60,207.20"/>
    </edge>
    <edge id=":n2_0_4" function="internal">
        <lane id=":n2_0_4_0" index="0" speed="8.00" length="14.19" shape="7.20,201.60 3.35,201.05 0.60,199.40 -1.05,196.65 -1.60,192.80"/>
    </edge>
    <edge id=":n2_0_5" function="internal">
        <lane id=":n2_0_5_0" index="0" speed="3.65" length="4.67" shape="7.20,201.60 6.00,200.80 5.60,200.00 6.00,199.20 7.20,198.40"/>
    </edge>
    <edge id=":n2_0_6" function="internal">
        <lane id=":n2_0_6_0" index="0" speed="6.51" length="9.03" shape="1.60,192.80 1.95,195.25 3.00,197.00 4.75,198.05 7.20,198.40"/>
    </edge>
    <edge id=":n2_0_7" function="internal">
        <lane id=":n2_0_7_0" index="0" speed="13.89" length="14.40" shape="1.60,192.80 1.60,207.20"/>
    </edge>
    <edge id=":n2_0_8" function="internal">
        <lane id=":n2_0_8_0" index="0" speed="3.65" length="1.44" shape="1.60,192.80 0.80,194.00"/>
    </edge>
    <edge id=":n2_0_11" function="internal">
        <lane id=":n2_0_11_0" index="0" speed="3.65" length="3.23" shape="0.80,194.00 0.00,194.40 -0.80,194.00 -1.60,192.80"/>
    </edge>
    <edge id=":n2_1_0" function="internal">
        <lane id=":n2_1_0_0" index="0" speed="6.51" length="9.03" shape="98.40,207.20 98.05,204.75 97.00,203.00 95.25,201.95 92.80,201.60"/>
    </edge>
    <edge id=":n2_1_1" function="internal">
        <lane id=":n2_1_1_0" index="0" speed="13.89" length="14.40" shape="98.40,207.20 98.40,192.80"/>
    </edge>
    <edge id=":n2_1_2" function="internal">
        <lane id=":n2_1_2_0" index="0" speed="8.00" length="4.07" shape="98.40,207.20 98.95,203.35 99.04,203.20"/>
    </edge>
    <edge id=":n2_1_3" function="internal">
        <lane id=":n2_1_3_0" index="0" speed="3.65" length="1.44" shape="98.40,207.20 99.20,206.00"/>
    </edge>
    <edge id=":n2_1_16" function="internal">
        <lane id=":n2_1_16_0" index="0" speed="8.00" length="10.13" shape="99.04,203.20 100.60,200.60 103.35,198.95 107.20,198.40"/>
    </edge>
    <edge id=":n2_1_17" function="internal">
        <lane id=":n2_1_17_0" index="0" speed="3.65" length="3.23" shape="99.20,206.00 100.00,205.60 100.80,206.00 101.60,207.20"/>
    </edge>
    <edge id=":n2_1_4" function="internal">
        <lane id=":n2_1_4_0" index="0" speed="6.51" length="9.03" shape="107.20,201.60 104.75,201.95 103.00,203.00 101.95,204.75 101.60,207.20"/>
    </edge>
    <edge id=":n2_1_5" function="internal">
        <lane id=":n2_1_5_0" index="0" speed="13.89" length="14.40" shape="107.20,201.60 92.80,201.60"/>
    </edge>
    <edge id=":n2_1_6" function="internal">
        <lane id=":n2_1_6_0" index="0" speed="8.00" length="14.19" shape="107.20,201.60 103.35,201.05 100.60,199.40 98.95,196.65 98.40,192.80"/>
    </edge>
    <edge id=":n2_1_7" function="internal">
        <lane id=":n2_1_7_0" index="0" speed="3.65" length="4.67" shape="107.20,201.60 106.00,200.80 105.60,200.00 106.00,199.20 107.20,198.40"/>
    </edge>
    <edge id=":n2_1_8" function="internal">
        <lane id=":n2_1_8_0" index="0" speed="6.51" length="9.03" shape="101.60,192.80 101.95,195.25 103.00,197.00 104.75,198.05 107.20,198.40"/>
    </edge>
    <edge id=":n2_1_9" function="internal">
        <lane id=":n2_1_9_0" index="0" speed="13.89" length="14.40" shape="101.60,192.80 101.60,207.20"/>
    </edge>
    <edge id=":n2_1_10" function="internal">
        <lane id=":n2_1_10_0" index="0" speed="8.00" length="4.07" shape="101.60,192.80 101.05,196.65 100.96,196.80"/>
    </edge>
    <edge id=":n2_1_11" function="internal">
        <lane id=":n2_1_11_0" index="0" speed="3.65" length="1.44" shape="101.60,192.80 100.80,194.00"/>
    </edge>
    <edge id=":n2_1_18" function="internal">
        <lane id=":n2_1_18_0" index="0" speed="8.00" length="10.13" shape="100.96,196.80 99.40,199.40 96.65,201.05 92.80,201.60"/>
    </edge>
    <edge id=":n2_1_19" function="internal">
        <lane id=":n2_1_19_0" index="0" speed="3.65" length="3.23" shape="100.80,194.00 100.00,194.40 99.20,194.00 98.40,192.80"/>
    </edge>
    <edge id=":n2_1_12" function="internal">
        <lane id=":n2_1_12_0" index="0" speed="6.51" length="9.03" shape="92.80,198.40 95.25,198.05 97.00,197.00 98.05,195.25 98.40,192.80"/>
    </edge>
    <edge id=":n2_1_13" function="internal">
        <lane id=":n2_1_13_0" index="0" speed="13.89" length="14.40" shape="92.80,198.40 107.20,198.40"/>
    </edge>
    <edge id=":n2_1_14" function="internal">
        <lane id=":n2_1_14_0" index="0" speed="8.00" length="14.19" shape="92.80,198.40 96.65,198.95 99.40,200.60 101.05,203.35 101.60,207.20"/>
    </edge>
    <edge id=":n2_1_15" function="internal">
        <lane id=":n2_1_15_0" index="0" speed="3.65" length="4.67" shape="92.80,198.40 94.00,199.20 94.40,200.00 94.00,200.80 92.80,201.60"/>
    </edge>
    <edge id=":n2_2_0" function="internal">
        <lane id=":n2_2_0_0" index="0" speed="6.51" length="9.03" shape="198.40,207.20 198.05,204.75 197.00,203.00 195.25,201.95 192.80,201.60"/>
    </edge>
    <edge id=":n2_2_1" function="internal">
        <lane id=":n2_2_1_0" index="0" speed="13.89" length="14.40" shape="198.40,207.20 198.40,192.80"/>
    </edge>
    <edge id=":n2_2_2" function="internal">
        <lane id=":n2_2_2_0" index="0" speed="8.00" length="4.07" shape="198.40,207.20 198.95,203.35 199.04,203.20"/>
    </edge>
    <edge id=":n2_2_3" function="internal">
        <lane id=":n2_2_3_0" index="0" speed="3.65" length="1.44" shape="198.40,207.20 199.20,206.00"/>
    </edge>
    <edge id=":n2_2_16" function="internal">
        <lane id=":n2_2_16_0" index="0" speed="8.00" length="10.13" shape="199.04,203.20 200.60,200.60 203.35,198.95 207.20,198.40"/>
    </edge>
    <edge id=":n2_2_17" function="internal">
        <lane id=":n2_2_17_0" index="0" speed="3.65" length="3.23" shape="199.20,206.00 200.00,205.60 200.80,206.00 201.60,207.20"/>
    </edge>
    <edge id=":n2_2_4" function="internal">
        <lane id=":n2_2_4_0" index="0" speed="6.51" length="9.03" shape="207.20,201.60 204.75,201.95 203.00,203.00 201.95,204.75 201.60,207.20"/>
    </edge>
    <edge id=":n2_2_5" function="internal">
        <lane id=":n2_2_5_0" index="0" speed="13.89" length="14.40" shape="207.20,201.60 192.80,201.60"/>
    </edge>
    <edge id=":n2_2_6" function="internal">
        <lane id=":n2_2_6_0" index="0" speed="8.00" length="14.19" shape="207.20,201.60 203.35,201.05 200.60,199.40 198.95,196.65 198.40,192.80"/>
    </edge>
    <edge id=":n2_2_7" function="internal">
        <lane id=":n2_2_7_0" index="0" speed="3.65" length="4.67" shape="207.20,201.60 206.00,200.80 205.60,200.00 206.00,199.20 207.20,198.40"/>
    </edge>
    <edge id=":n2_2_8" function="internal">
        <lane id=":n2_2_8_0" index="0" speed="6.51" length="9.03" shape="201.60,192.80 201.95,195.25 203.00,197.00 204.75,198.05 207.20,198.40"/>
    </edge>
    <edge id=":n2_2_9" function="internal">
        <lane id=":n2_2_9_0" index="0" speed="13.89" length="14.40" shape="201.60,192.80 201.60,207.20"/>
    </edge>
    <edge id=":n2_2_10" function="internal">
        <lane id=":n2_2_10_0" index="0" speed="8.00" length="4.07" shape="201.60,192.80 201.05,196.65 200.96,196.80"/>
    </edge>
    <edge id=":n2_2_11" function="internal">
        <lane id=":n2_2_11_0" index="0" speed="3.65" length="1.44" shape="201.60,192.80 200.80,194.00"/>
    </edge>
    <edge id=":n2_2_18" function="internal">
        <lane id=":n2_2_18_0" index="0" speed="8.00" length="10.13" shape="200.96,196.80 199.40,199.40 196.65,201.05 192.80,201.60"/>
    </edge>
    <edge id=":n2_2_19" function="internal">
        <lane id=":n2_2_19_0" index="0" speed="3.65" length="3.23" shape="200.80,194.00 200.00,194.40 199.20,194.00 198.40,192.80"/>
    </edge>
    <edge id=":n2_2_12" function="internal">
        <lane id=":n2_2_12_0" index="0" speed="6.51" length="9.03" shape="192.80,198.40 195.25,198.05 197.00,197.00 198.05,195.25 198.40,192.80"/>
    </edge>
    <edge id=":n2_2_13" function="internal">
        <lane id=":n2_2_13_0" index="0" speed="13.89" length="14.40" shape="192.80,198.40 207.20,198.40"/>
    </edge>
    <edge id=":n2_2_14" function="internal">
        <lane id=":n2_2_14_0" index="0" speed="8.00" length="14.19" shape="192.80,198.40 196.65,198.95 199.40,200.60 201.05,203.35 201.60,207.20"/>
    </edge>
    <edge id=":n2_2_15" function="internal">
        <lane id=":n2_2_15_0" index="0" speed="3.65" length="4.67" shape="192.80,198.40 194.00,199.20 194.40,200.00 194.00,200.80 192.80,201.60"/>
    </edge>
    <edge id=":n2_3_0" function="internal">
        <lane id=":n2_3_0_0" index="0" speed="6.51" length="9.03" shape="307.20,201.60 304.75,201.95 303.00,203.00 301.95,204.75 301.60,207.20"/>
    </edge>
    <edge id=":n2_3_1" function="internal">
        <lane id=":n2_3_1_0" index="0" speed="13.89" length="11.20" shape="307.20,201.60 296.00,201.60"/>
    </edge>
    <edge id=":n2_3_2" function="internal">
        <lane id=":n2_3_2_0" index="0" speed="3.65" length="1.44" shape="307.20,201.60 306.00,200.80"/>
    </edge>
    <edge id=":n2_3_9" function="internal">
        <lane id=":n2_3_9_0" index="0" speed="3.65" length="3.23" shape="306.00,200.80 305.60,200.00 306.00,199.20 307.20,198.40"/>
    </edge>
    <edge id=":n2_3_3" function="internal">
        <lane id=":n2_3_3_0" index="0" speed="6.51" length="9.03" shape="301.60,192.80 301.95,195.25 303.00,197.00 304.75,198.05 307.20,198.40"/>
    </edge>
    <edge id=":n2_3_4" function="internal">
        <lane id=":n2_3_4_0" index="0" speed="13.89" length="14.40" shape="301.60,192.80 301.60,207.20"/>
    </edge>
    <edge id=":n2_3_5" function="internal">
        <lane id=":n2_3_5_0" index="0" speed="7.33" length="11.73" shape="301.60,192.80 301.25,196.65 300.20,199.40 298.45,201.05 296.00,201.60"/>
    </edge>
    <edge id=":n2_3_6" function="internal">
        <lane id=":n2_3_6_0" index="0" speed="13.89" length="11.20" shape="296.00,198.40 307.20,198.40"/>
    </edge>
    <edge id=":n2_3_7" function="internal">
        <lane id=":n2_3_7_0" index="0" speed="7.33" length="2.51" shape="296.00,198.40 298.45,198.95"/>
    </edge>
    <edge id=":n2_3_8" function="internal">
        <lane id=":n2_3_8_0" index="0" speed="3.65" length="1.44" shape="296.00,198.40 297.20,199.20"/>
    </edge>
    <edge id=":n2_3_10" function="internal">
        <lane id=":n2_3_10_0" index="0" speed="7.33" length="9.21" shape="298.45,198.95 300.20,200.60 301.25,203.35 301.60,207.20"/>
    </edge>
    <edge id=":n2_3_11" function="internal">
        <lane id=":n2_3_11_0" index="0" speed="3.65" length="3.23" shape="297.20,199.20 297.60,200.00 297.20,200.80 296.00,201.60"/>
    </edge>
    <edge id=":n2_4_0" function="internal">
        <lane id=":n2_4_0_0" index="0" speed="6.51" length="9.03" shape="398.40,207.20 398.05,204.75 397.00,203.00 395.25,201.95 392.80,201.60"/>
    </edge>
    <edge id=":n2_4_1" function="internal">
        <lane id=":n2_4_1_0" index="0" speed="13.89" length="14.40" shape="398.40,207.20 398.40,192.80"/>
    </edge>
    <edge id=":n2_4_2" function="internal">
        <lane id=":n2_4_2_0" index="0" speed="8.00" length="4.07" shape="398.40,207.20 398.95,203.35 399.04,203.20"/>
    </edge>
    <edge id=":n2_4_3" function="internal">
        <lane id=":n2_4_3_0" index="0" speed="3.65" length="1.44" shape="398.40,207.20 399.20,206.00"/>
    </edge>
    <edge id=":n2_4_16" function="internal">
        <lane id=":n2_4_16_0" index="0" speed="8.00" length="10.13" shape="399.04,203.20 400.60,200.60 403.35,198.95 407.20,198.40"/>
    </edge>
    <edge id=":n2_4_17" function="internal">
        <lane id=":n2_4_17_0" index="0" speed="3.65" length="3.23" shape="399.20,206.00 400.00,205.60 400.80,206.00 401.60,207.20"/>
    </edge>
    <edge id=":n2_4_4" function="internal">
        <lane id=":n2_4_4_0" index="0" speed="6.51" length="9.03" shape="407.20,201.60 404.75,201.95 403.00,203.00 401.95,204.75 401.60,207.20"/>
    </edge>
    <edge id=":n2_4_5" function="internal">
        <lane id=":n2_4_5_0" index="0" speed="13.89" length="14.40" shape="407.20,201.60 392.80,201.60"/>
    </edge>
    <edge id=":n2_4_6" function="internal">
        <lane id=":n2_4_6_0" index="0" speed="8.00" length="14.19" shape="407.20,201.60 403.35,201.05 400.60,199.40 398.95,196.65 398.40,192.80"/>
    </edge>
    <edge id=":n2_4_7" function="internal">
        <lane id=":n2_4_7_0" index="0" speed="3.65" length="4.67" shape="407.20,201.60 406.00,200.80 405.60,200.00 406.00,199.20 407.20,198.40"/>
    </edge>
    <edge id=":n2_4_8" function="internal">
        <lane id=":n2_4_8_0" index="0" speed="6.51" length="9.03" shape="401.60,192.80 401.95,195.25 403.00,197.00 404.75,198.05 407.20,198.40"/>
    </edge>
    <edge id=":n2_4_9" function="internal">
        <lane id=":n2_4_9_0" index="0" speed="13.89" length="14.40" shape="401.60,192.80 401.60,207.20"/>
    </edge>
    <edge id=":n2_4_10" function="internal">
        <lane id=":n2_4_10_0" index="0" speed="8.00" length="4.07" shape="401.60,192.80 401.05,196.65 400.96,196.80"/>
    </edge>
    <edge id=":n2_4_11" function="internal">
        <lane id=":n2_4_11_0" index="0" speed="3.65" length="1.44" shape="401.60,192.80 400.80,194.00"/>
    </edge>
    <edge id=":n2_4_18" function="internal">
        <lane id=":n2_4_18_0" index="0" speed="8.00" length="10.13" shape="400.96,196.80 399.40,199.40 396.65,201.05 392.80,201.60"/>
    </edge>
    <edge id=":n2_4_19" function="internal">
        <lane id=":n2_4_19_0" index="0" speed="3.65" length="3.23" shape="400.80,194.00 400.00,194.40 399.20,194.00 398.40,192.80"/>
    </edge>
    <edge id=":n2_4_12" function="internal">
        <lane id=":n2_4_12_0" index="0" speed="6.51" length="9.03" shape="392.80,198.40 395.25,198.05 397.00,197.00 398.05,195.25 398.40,192.80"/>
    </edge>
    <edge id=":n2_4_13" function="internal">
        <lane id=":n2_4_13_0" index="0" speed="13.89" length="14.40" shape="392.80,198.40 407.20,198.40"/>
    </edge>
    <edge id=":n2_4_14" function="internal">
        <lane id=":n2_4_14_0" index="0" speed="8.00" length="14.19" shape="392.80,198.40 396.65,198.95 399.40,200.60 401.05,203.35 401.60,207.20"/>
    </edge>
    <edge id=":n2_4_15" function="internal">
        <lane id=":n2_4_15_0" index="0" speed="3.65" length="4.67" shape="392.80,198.40 394.00,199.20 394.40,200.00 394.00,200.80 392.80,201.60"/>
    </edge>
    <edge id=":n2_5_0" function="internal">
        <lane id=":n2_5_0_0" index="0" speed="6.51" length="9.03" shape="498.40,207.20 498.05,204.75 497.00,203.00 495.25,201.95 492.80,201.60"/>
    </edge>
    <edge id=":n2_5_1" function="internal">
        <lane id=":n2_5_1_0" index="0" speed="13.89" length="14.40" shape="498.40,207.20 498.40,192.80"/>
    </edge>
    <edge id=":n2_5_2" function="internal">
        <lane id=":n2_5_2_0" index="0" speed="8.00" length="4.07" shape="498.40,207.20 498.95,203.35 499.04,203.20"/>
    </edge>
    <edge id=":n2_5_3" function="internal">
        <lane id=":n2_5_3_0" index="0" speed="3.65" length="1.44" shape="498.40,207.20 499.20,206.00"/>
    </edge>
    <edge id=":n2_5_16" function="internal">
        <lane id=":n2_5_16_0" index="0" speed="8.00" length="10.13" shape="499.04,203.20 500.60,200.60 503.35,198.95 507.20,198.40"/>
    </edge>
    <edge id=":n2_5_17" function="internal">
        <lane id=":n2_5_17_0" index="0" speed="3.65" length="3.23" shape="499.20,206.00 500.00,205.60 500.80,206.00 501.60,207.20"/>
    </edge>
    <edge id=":n2_5_4" function="internal">
        <lane id=":n2_5_4_0" index="0" speed="6.51" length="9.03" shape="507.20,201.60 504.75,201.95 503.00,203.00 501.95,204.75 501.60,207.20"/>
    </edge>
    <edge id=":n2_5_5" function="internal">
        <lane id=":n2_5_5_0" index="0" speed="13.89" length="14.40" shape="507.20,201.60 492.80,201.60"/>
    </edge>
    <edge id=":n2_5_6" function="internal">
        <lane id=":n2_5_6_0" index="0" speed="8.00" length="14.19" shape="507.20,201.60 503.35,201.05 500.60,199.40 498.95,196.65 498.40,192.80"/>
    </edge>
    <edge id=":n2_5_7" function="internal">
        <lane id=":n2_5_7_0" index="0" speed="3.65" length="4.67" shape="507.20,201.60 506.00,200.80 505.60,200.00 506.00,199.20 507.20,198.40"/>
    </edge>
    <edge id=":n2_5_8" function="internal">
        <lane id=":n2_5_8_0" index="0" speed="6.51" length="9.03" shape="501.60,192.80 501.95,195.25 503.00,197.00 504.75,198.05 507.20,198.40"/>
    </edge>
    <edge id=":n2_5_9" function="internal">
        <lane id=":n2_5_9_0" index="0" speed="13.89" length="14.40" shape="501.60,192.80 501.60,207.20"/>
    </edge>
    <edge id=":n2_5_10" function="internal">
        <lane id=":n2_5_10_0" index="0" speed="8.00" length="4.07" shape="501.60,192.80 501.05,196.65 500.96,196.80"/>
    </edge>
    <edge id=":n2_5_11" function="internal">
        <lane id=":n2_5_11_0" index="0" speed="3.65" length="1.44" shape="501.60,192.80 500.80,194.00"/>
    </edge>
    <edge id=":n2_5_18" function="internal">
        <lane id=":n2_5_18_0" index="0" speed="8.00" length="10.13" shape="500.96,196.80 499.40,199.40 496.65,201.05 492.80,201.60"/>
    </edge>
    <edge id=":n2_5_19" function="internal">
        <lane id=":n2_5_19_0" index="0" speed="3.65" length="3.23" shape="500.80,194.00 500.00,194.40 499.20,194.00 498.40,192.80"/>
    </edge>
    <edge id=":n2_5_12" function="internal">
        <lane id=":n2_5_12_0" index="0" speed="6.51" length="9.03" shape="492.80,198.40 495.25,198.05 497.00,197.00 498.05,195.25 498.40,192.80"/>
    </edge>
    <edge id=":n2_5_13" function="internal">
        <lane id=":n2_5_13_0" index="0" speed="13.89" length="14.40" shape="492.80,198.40 507.20,198.40"/>
    </edge>
    <edge id=":n2_5_14" function="internal">
        <lane id=":n2_5_14_0" index="0" speed="8.00" length="14.19" shape="492.80,198.40 496.65,198.95 499.40,200.60 501.05,203.35 501.60,207.20"/>
    </edge>
    <edge id=":n2_5_15" function="internal">
        <lane id=":n2_5_15_0" index="0" speed="3.65" length="4.67" shape="492.80,198.40 494.00,199.20 494.40,200.00 494.00,200.80 492.80,201.60"/>
    </edge>
    <edge id=":n2_6_0" function="internal">
        <lane id=":n2_6_0_0" index="0" speed="6.51" length="9.03" shape="598.40,207.20 598.05,204.75 597.00,203.00 595.25,201.95 592.80,201.60"/>
    </edge>
    <edge id=":n2_6_1" function="internal">
        <lane id=":n2_6_1_0" index="0" speed="13.89" length="14.40" shape="598.40,207.20 598.40,192.80"/>
    </edge>
    <edge id=":n2_6_2" function="internal">
        <lane id=":n2_6_2_0" index="0" speed="3.65" length="1.44" shape="598.40,207.20 599.20,206.00"/>
    </edge>
    <edge id=":n2_6_9" function="internal">
        <lane id=":n2_6_9_0" index="0" speed="3.65" length="3.23" shape="599.20,206.00 600.00,205.60 600.80,206.00 601.60,207.20"/>
    </edge>
    <edge id=":n2_6_3" function="internal">
        <lane id=":n2_6_3_0" index="0" speed="13.89" length="14.40" shape="601.60,192.80 601.60,207.20"/>
    </edge>
    <edge id=":n2_6_4" function="internal">
        <lane id=":n2_6_4_0" index="0" speed="8.00" length="4.07" shape="601.60,192.80 601.05,196.65 600.96,196.80"/>
    </edge>
    <edge id=":n2_6_5" function="internal">
        <lane id=":n2_6_5_0" index="0" speed="3.65" length="1.44" shape="601.60,192.80 600.80,194.00"/>
    </edge>
    <edge id=":n2_6_10" function="internal">
        <lane id=":n2_6_10_0" index="0" speed="8.00" length="10.13" shape="600.96,196.80 599.40,199.40 596.65,201.05 592.80,201.60"/>
    </edge>
    <edge id=":n2_6_11" function="internal">
        <lane id=":n2_6_11_0" index="0" speed="3.65" length="3.23" shape="600.80,194.00 600.00,194.40 599.20,194.00 598.40,192.80"/>
    </edge>
    <edge id=":n2_6_6" function="internal">
        <lane id=":n2_6_6_0" index="0" speed="6.51" length="9.03" shape="592.80,198.40 595.25,198.05 597.00,197.00 598.05,195.25 598.40,192.80"/>
    </edge>
    <edge id=":n2_6_7" function="internal">
        <lane id=":n2_6_7_0" index="0" speed="8.00" length="14.19" shape="592.80,198.40 596.65,198.95 599.40,200.60 601.05,203.35 601.60,207.20"/>
    </edge>
    <edge id=":n2_6_8" function="internal">
        <lane id=":n2_6_8_0" index="0" speed="3.65" length="4.67" shape="592.80,198.40 594.00,199.20 594.40,200.00 594.00,200.80 592.80,201.60"/>
    </edge>
    <edge id=":n3_0_0" function="internal">
        <lane id=":n3_0_0_0" index="0" speed="13.89" length="14.40" shape="-1.60,307.20 -1.60,292.80"/>
    </edge>
    <edge id=":n3_0_1" function="internal">
        <lane id=":n3_0_1_0" index="0" speed="8.00" length="4.07" shape="-1.60,307.20 -1.05,303.35 -0.96,303.20"/>
    </edge>
    <edge id=":n3_0_2" function="internal">
        <lane id=":n3_0_2_0" index="0" speed="3.65" length="1.44" shape="-1.60,307.20 -0.80,306.00"/>
    </edge>
    <edge id=":n3_0_9" function="internal">
        <lane id=":n3_0_9_0" index="0" speed="8.00" length="10.13" shape="-0.96,303.20 0.60,300.60 3.35,298.95 7.20,298.40"/>
    </edge>
    <edge id=":n3_0_10" function="internal">
        <lane id=":n3_0_10_0" index="0" speed="3.65" length="3.23" shape="-0.80,306.00 0.00,305.60 0.80,306.00 1.60,307.20"/>
    </edge>
    <edge id=":n3_0_3" function="internal">
        <lane id=":n3_0_3_0" index="0" speed="6.51" length="9.03" shape="7.20,301.60 4.75,301.95 3.00,303.00 1.95,304.75 1.60,307.20"/>
    </edge>
    <edge id=":n3_0_4" function="internal">
        <lane id=":n3_0_4_0" index="0" speed="8.00" length="14.19" shape="7.20,301.60 3.35,301.05 0.60,299.40 -1.05,296.65 -1.60,292.80"/>
    </edge>
    <edge id=":n3_0_5" function="internal">
        <lane id=":n3_0_5_0" index="0" speed="3.65" length="4.67" shape="7.20,301.60 6.00,300.80 5.60,300.00 6.00,299.20 7.20,298.40"/>
    </edge>
    <edge id=":n3_0_6" function="internal">
        <lane id=":n3_0_6_0" index="0" speed="6.51" length="9.03" shape="1.60,292.80 1.95,295.25 3.00,297.00 4.75,298.05 7.20,298.40"/>
    </edge>
    <edge id=":n3_0_7" function="internal">
        <lane id=":n3_0_7_0" index="0" speed="13.89" length="14.40" shape="1.60,292.80 1.60,307.20"/>
    </edge>
    <edge id=":n3_0_8" function="internal">
        <lane id=":n3_0_8_0" index="0" speed="3.65" length="1.44" shape="1.60,292.80 0.80,294.00"/>
    </edge>
    <edge id=":n3_0_11" function="internal">
        <lane id=":n3_0_11_0" index="0" speed="3.65" length="3.23" shape="0.80,294.00 0.00,294.40 -0.80,294.00 -1.60,292.80"/>
    </edge>
    <edge id=":n3_1_0" function="internal">
        <lane id=":n3_1_0_0" index="0" speed="6.51" length="9.03" shape="98.40,307.20 98.05,304.75 97.00,303.00 95.25,301.95 92.80,301.60"/>
    </edge>
    <edge id=":n3_1_1" function="internal">
        <lane id=":n3_1_1_0" index="0" speed="13.89" length="14.40" shape="98.40,307.20 98.40,292.80"/>
    </edge>
    <edge id=":n3_1_2" function="internal">
        <lane id=":n3_1_2_0" index="0" speed="8.00" length="4.07" shape="98.40,307.20 98.95,303.35 99.04,303.20"/>
    </edge>
    <edge id=":n3_1_3" function="internal">
        <lane id=":n3_1_3_0" index="0" speed="3.65" length="1.44" shape="98.40,307.20 99.20,306.00"/>
    </edge>
    <edge id=":n3_1_16" function="internal">
        <lane id=":n3_1_16_0" index="0" speed="8.00" length="10.13" shape="99.04,303.20 100.60,300.60 103.35,298.95 107.20,298.40"/>
    </edge>
    <edge id=":n3_1_17" function="internal">
        <lane id=":n3_1_17_0" index="0" speed="3.65" length="3.23" shape="99.20,306.00 100.00,305.60 100.80,306.00 101.60,307.20"/>
    </edge>
    <edge id=":n3_1_4" function="internal">
        <lane id=":n3_1_4_0" index="0" speed="6.51" length="9.03" shape="107.20,301.60 104.75,301.95 103.00,303.00 101.95,304.75 101.60,307.20"/>
    </edge>
    <edge id=":n3_1_5" function="internal">
        <lane id=":n3_1_5_0" index="0" speed="13.89" length="14.40" shape="107.20,301.60 92.80,301.60"/>
    </edge>
    <edge id=":n3_1_6" function="internal">
        <lane id=":n3_1_6_0" index="0" speed="8.00" length="14.19" shape="107.20,301.60 103.35,301.05 100.60,299.40 98.95,296.65 98.40,292.80"/>
    </edge>
    <edge id=":n3_1_7" function="internal">
        <lane id=":n3_1_7_0" index="0" speed="3.65" length="4.67" shape="107.20,301.60 106.00,300.80 105.60,300.00 106.00,299.20 107.20,298.40"/>
    </edge>
    <edge id=":n3_1_8" function="internal">
        <lane id=":n3_1_8_0" index="0" speed="6.51" length="9.03" shape="101.60,292.80 101.95,295.25 103.00,297.00 104.75,298.05 107.20,298.40"/>
    </edge>
    <edge id=":n3_1_9" function="internal">
        <lane id=":n3_1_9_0" index="0" speed="13.89" length="14.40" shape="101.60,292.80 101.60,307.20"/>
    </edge>
    <edge id=":n3_1_10" function="internal">
        <lane id=":n3_1_10_0" index="0" speed="8.00" length="4.07" shape="101.60,292.80 101.05,296.65 100.96,296.80"/>
    </edge>
    <edge id=":n3_1_11" function="internal">
        <lane id=":n3_1_11_0" index="0" speed="3.65" length="1.44" shape="101.60,292.80 100.80,294.00"/>
    </edge>
    <edge id=":n3_1_18" function="internal">
        <lane id=":n3_1_18_0" index="0" speed="8.00" length="10.13" shape="100.96,296.80 99.40,299.40 96.65,301.05 92.80,301.60"/>
    </edge>
    <edge id=":n3_1_19" function="internal">
        <lane id=":n3_1_19_0" index="0" speed="3.65" length="3.23" shape="100.80,294.00 100.00,294.40 99.20,294.00 98.40,292.80"/>
    </edge>
    <edge id=":n3_1_12" function="internal">
        <lane id=":n3_1_12_0" index="0" speed="6.51" length="9.03" shape="92.80,298.40 95.25,298.05 97.00,297.00 98.05,295.25 98.40,292.80"/>
    </edge>
    <edge id=":n3_1_13" function="internal">
        <lane id=":n3_1_13_0" index="0" speed="13.89" length="14.40" shape="92.80,298.40 107.20,298.40"/>
    </edge>
    <edge id=":n3_1_14" function="internal">
        <lane id=":n3_1_14_0" index="0" speed="8.00" length="14.19" shape="92.80,298.40 96.65,298.95 99.40,300.60 101.05,303.35 101.60,307.20"/>
    </edge>
    <edge id=":n3_1_15" function="internal">
        <lane id=":n3_1_15_0" index="0" speed="3.65" length="4.67" shape="92.80,298.40 94.00,299.20 94.40,300.00 94.00,300.80 92.80,301.60"/>
    </edge>
    <edge id=":n3_2_0" function="internal">
        <lane id=":n3_2_0_0" index="0" speed="6.51" length="9.03" shape="198.40,307.20 198.05,304.75 197.00,303.00 195.25,301.95 192.80,301.60"/>
    </edge>
    <edge id=":n3_2_1" function="internal">
        <lane id=":n3_2_1_0" index="0" speed="13.89" length="14.40" shape="198.40,307.20 198.40,292.80"/>
    </edge>
    <edge id=":n3_2_2" function="internal">
        <lane id=":n3_2_2_0" index="0" speed="8.00" length="4.07" shape="198.40,307.20 198.95,303.35 199.04,303.20"/>
    </edge>
    <edge id=":n3_2_3" function="internal">
        <lane id=":n3_2_3_0" index="0" speed="3.65" length="1.44" shape="198.40,307.20 199.20,306.00"/>
    </edge>
    <edge id=":n3_2_16" function="internal">
        <lane id=":n3_2_16_0" index="0" speed="8.00" length="10.13" shape="199.04,303.20 200.60,300.60 203.35,298.95 207.20,298.40"/>
    </edge>
    <edge id=":n3_2_17" function="internal">
        <lane id=":n3_2_17_0" index="0" speed="3.65" length="3.23" shape="199.20,306.00 200.00,305.60 200.80,306.00 201.60,307.20"/>
    </edge>
    <edge id=":n3_2_4" function="internal">
        <lane id=":n3_2_4_0" index="0" speed="6.51" length="9.03" shape="207.20,301.60 204.75,301.95 203.00,303.00 201.95,304.75 201.60,307.20"/>
    </edge>
    <edge id=":n3_2_5" function="internal">
        <lane id=":n3_2_5_0" index="0" speed="13.89" length="14.40" shape="207.20,301.60 192.80,301.60"/>
    </edge>
    <edge id=":n3_2_6" function="internal">
        <lane id=":n3_2_6_0" index="0" speed="8.00" length="14.19" shape="207.20,301.60 203.35,301.05 200.60,299.40 198.95,296.65 198.40,292.80"/>
    </edge>
    <edge id=":n3_2_7" function="internal">
        <lane id=":n3_2_7_0" index="0" speed="3.65" length="4.67" shape="207.20,301.60 206.00,300.80 205.60,300.00 206.00,299.20 207.20,298.40"/>
    </edge>
    <edge id=":n3_2_8" function="internal">
        <lane id=":n3_2_8_0" index="0" speed="6.51" length="9.03" shape="201.60,292.80 201.95,295.25 203.00,297.00 204.75,298.05 207.20,298.40"/>
    </edge>
    <edge id=":n3_2_9" function="internal">
        <lane id=":n3_2_9_0" index="0" speed="13.89" length="14.40" shape="201.60,292.80 201.60,307.20"/>
    </edge>
    <edge id=":n3_2_10" function="internal">
        <lane id=":n3_2_10_0" index="0" speed="8.00" length="4.07" shape="201.60,292.80 201.05,296.65 200.96,296.80"/>
    </edge>
    <edge id=":n3_2_11" function="internal">
        <lane id=":n3_2_11_0" index="0" speed="3.65" length="1.44" shape="201.60,292.80 200.80,294.00"/>
    </edge>
    <edge id=":n3_2_18" function="internal">
        <lane id=":n3_2_18_0" index="0" speed="8.00" length="10.13" shape="200.96,296.80 199.40,299.40 196.65,301.05 192.80,301.60"/>
    </edge>
    <edge id=":n3_2_19" function="internal">
        <lane id=":n3_2_19_0" index="0" speed="3.65" length="3.23" shape="200.80,294.00 200.00,294.40 199.20,294.00 198.40,292.80"/>
    </edge>
    <edge id=":n3_2_12" function="internal">
        <lane id=":n3_2_12_0" index="0" speed="6.51" length="9.03" shape="192.80,298.40 195.25,298.05 197.00,297.00 198.05,295.25 198.40,292.80"/>
    </edge>
    <edge id=":n3_2_13" function="internal">
        <lane id=":n3_2_13_0" index="0" speed="13.89" length="14.40" shape="192.80,298.40 207.20,298.40"/>
    </edge>
    <edge id=":n3_2_14" function="internal">
        <lane id=":n3_2_14_0" index="0" speed="8.00" length="14.19" shape="192.80,298.40 196.65,298.95 199.40,300.60 201.05,303.35 201.60,307.20"/>
    </edge>
    <edge id=":n3_2_15" function="internal">
        <lane id=":n3_2_15_0" index="0" speed="3.65" length="4.67" shape="192.80,298.40 194.00,299.20 194.40,300.00 194.00,300.80 192.80,301.60"/>
    </edge>
    <edge id=":n3_3_0" function="internal">
        <lane id=":n3_3_0_0" index="0" speed="6.51" length="9.03" shape="307.20,301.60 304.75,301.95 303.00,303.00 301.95,304.75 301.60,307.20"/>
    </edge>
    <edge id=":n3_3_1" function="internal">
        <lane id=":n3_3_1_0" index="0" speed="13.89" length="11.20" shape="307.20,301.60 296.00,301.60"/>
    </edge>
    <edge id=":n3_3_2" function="internal">
        <lane id=":n3_3_2_0" index="0" speed="3.65" length="1.44" shape="307.20,301.60 306.00,300.80"/>
    </edge>
    <edge id=":n3_3_9" function="internal">
        <lane id=":n3_3_9_0" index="0" speed="3.65" length="3.23" shape="306.00,300.80 305.60,300.00 306.00,299.20 307.20,298.40"/>
    </edge>
    <edge id=":n3_3_3" function="internal">
        <lane id=":n3_3_3_0" index="0" speed="6.51" length="9.03" shape="301.60,292.80 301.95,295.25 303.00,297.00 304.75,298.05 307.20,298.40"/>
    </edge>
    <edge id=":n3_3_4" function="internal">
        <lane id=":n3_3_4_0" index="0" speed="13.89" length="14.40" shape="301.60,292.80 301.60,307.20"/>
    </edge>
    <edge id=":n3_3_5" function="internal">
        <lane id=":n3_3_5_0" index="0" speed="7.33" length="11.73" shape="301.60,292.80 301.25,296.65 300.20,299.40 298.45,301.05 296.00,301.60"/>
    </edge>
    <edge id=":n3_3_6" function="internal">
        <lane id=":n3_3_6_0" index="0" speed="13.89" length="11.20" shape="296.00,298.40 307.20,298.40"/>
    </edge>
    <edge id=":n3_3_7" function="internal">
        <lane id=":n3_3_7_0" index="0" speed="7.33" length="2.51" shape="296.00,298.40 298.45,298.95"/>
    </edge>
    <edge id=":n3_3_8" function="internal">
        <lane id=":n3_3_8_0" index="0" speed="3.65" length="1.44" shape="296.00,298.40 297.20,299.20"/>
    </edge>
    <edge id=":n3_3_10" function="internal">
        <lane id=":n3_3_10_0" index="0" speed="7.33" length="9.21" shape="298.45,298.95 300.20,300.60 301.25,303.35 301.60,307.20"/>
    </edge>
    <edge id=":n3_3_11" function="internal">
        <lane id=":n3_3_11_0" index="0" speed="3.65" length="3.23" shape="297.20,299.20 297.60,300.00 297.20,300.80 296.00,301.60"/>
    </edge>
    <edge id=":n3_4_0" function="internal">
        <lane id=":n3_4_0_0" index="0" speed="6.51" length="9.03" shape="398.40,307.20 398.05,304.75 397.00,303.00 395.25,301.95 392.80,301.60"/>
    </edge>
    <edge id=":n3_4_1" function="internal">
        <lane id=":n3_4_1_0" index="0" speed="13.89" length="14.40" shape="398.40,307.20 398.40,292.80"/>
    </edge>
    <edge id=":n3_4_2" function="internal">
        <lane id=":n3_4_2_0" index="0" speed="8.00" length="4.07" shape="398.40,307.20 398.95,303.35 399.04,303.20"/>
    </edge>
    <edge id=":n3_4_3" function="internal">
        <lane id=":n3_4_3_0" index="0" speed="3.65" length="1.44" shape="398.40,307.20 399.20,306.00"/>
    </edge>
    <edge id=":n3_4_16" function="internal">
        <lane id=":n3_4_16_0" index="0" speed="8.00" length="10.13" shape="399.04,303.20 400.60,300.60 403.35,298.95 407.20,298.40"/>
    </edge>
    <edge id=":n3_4_17" function="internal">
        <lane id=":n3_4_17_0" index="0" speed="3.65" length="3.23" shape="399.20,306.00 400.00,305.60 400.80,306.00 401.60,307.20"/>
    </edge>
    <edge id=":n3_4_4" function="internal">
        <lane id=":n3_4_4_0" index="0" speed="6.51" length="9.03" shape="407.20,301.60 404.75,301.95 403.00,303.00 401.95,304.75 401.60,307.20"/>
    </edge>
    <edge id=":n3_4_5" function="internal">
        <lane id=":n3_4_5_0" index="0" speed="13.89" length="14.40" shape="407.20,301.60 392.80,301.60"/>
    </edge>
    <edge id=":n3_4_6" function="internal">
        <lane id=":n3_4_6_0" index="0" speed="8.00" length="14.19" shape="407.20,301.60 403.35,301.05 400.60,299.40 398.95,296.65 398.40,292.80"/>
    </edge>
    <edge id=":n3_4_7" function="internal">
        <lane id=":n3_4_7_0" index="0" speed="3.65" length="4.67" shape="407.20,301.60 406.00,300.80 405.60,300.00 406.00,299.20 407.20,298.40"/>
    </edge>
    <edge id=":n3_4_8" function="internal">
        <lane id=":n3_4_8_0" index="0" speed="6.51" length="9.03" shape="401.60,292.80 401.95,295.25 403.00,297.00 404.75,298.05 407.20,298.40"/>
    </edge>
    <edge id=":n3_4_9" function="internal">
        <lane id=":n3_4_9_0" index="0" speed="13.89" length="14.40" shape="401.60,292.80 401.60,307.20"/>
    </edge>
    <edge id=":n3_4_10" function="internal">
        <lane id=":n3_4_10_0" index="0" speed="8.00" length="4.07" shape="401.60,292.80 401.05,296.65 400.96,296.80"/>
    </edge>
    <edge id=":n3_4_11" function="internal">
        <lane id=":n3_4_11_0" index="0" speed="3.65" length="1.44" shape="401.60,292.80 400.80,294.00"/>
    </edge>
    <edge id=":n3_4_18" function="internal">
        <lane id=":n3_4_18_0" index="0" speed="8.00" length="10.13" shape="400.96,296.80 399.40,299.40 396.65,301.05 392.80,301.60"/>
    </edge>
    <edge id=":n3_4_19" function="internal">
        <lane id=":n3_4_19_0" index="0" speed="3.65" length="3.23" shape="400.80,294.00 400.00,294.40 399.20,294.00 398.40,292.80"/>
    </edge>
    <edge id=":n3_4_12" function="internal">
        <lane id=":n3_4_12_0" index="0" speed="6.51" length="9.03" shape="392.80,298.40 395.25,298.05 397.00,297.00 398.05,295.25 398.40,292.80"/>
    </edge>
    <edge id=":n3_4_13" function="internal">
        <lane id=":n3_4_13_0" index="0" speed="13.89" length="14.40" shape="392.80,298.40 407.20,298.40"/>
    </edge>
    <edge id=":n3_4_14" function="internal">
        <lane id=":n3_4_14_0" index="0" speed="8.00" length="14.19" shape="392.80,298.40 396.65,298.95 399.40,300.60 401.05,303.35 401.60,307.20"/>
    </edge>
    <edge id=":n3_4_15" function="internal">
        <lane id=":n3_4_15_0" index="0" speed="3.65" length="4.67" shape="392.80,298.40 394.00,299.20 394.40,300.00 394.00,300.80 392.80,301.60"/>
    </edge>
    <edge id=":n3_5_0" function="internal">
        <lane id=":n3_5_0_0" index="0" speed="6.51" length="9.03" shape="498.40,307.20 498.05,304.75 497.00,303.00 495.25,301.95 492.80,301.60"/>
    </edge>
    <edge id=":n3_5_1" function="internal">
        <lane id=":n3_5_1_0" index="0" speed="13.89" length="14.40" shape="498.40,307.20 498.40,292.80"/>
    </edge>
    <edge id=":n3_5_2" function="internal">
        <lane id=":n3_5_2_0" index="0" speed="8.00" length="4.07" shape="498.40,307.20 498.95,303.35 499.04,303.20"/>
    </edge>
    <edge id=":n3_5_3" function="internal">
        <lane id=":n3_5_3_0" index="0" speed="3.65" length="1.44" shape="498.40,307.20 499.20,306.00"/>
    </edge>
    <edge id=":n3_5_16" function="internal">
        <lane id=":n3_5_16_0" index="0" speed="8.00" length="10.13" shape="499.04,303.20 500.60,300.60 503.35,298.95 507.20,298.40"/>
    </edge>
    <edge id=":n3_5_17" function="internal">
        <lane id=":n3_5_17_0" index="0" speed="3.65" length="3.23" shape="499.20,306.00 500.00,305.60 500.80,306.00 501.60,307.20"/>
    </edge>
    <edge id=":n3_5_4" function="internal">
        <lane id=":n3_5_4_0" index="0" speed="6.51" length="9.03" shape="507.20,301.60 504.75,301.95 503.00,303.00 501.95,304.75 501.60,307.20"/>
    </edge>
    <edge id=":n3_5_5" function="internal">
        <lane id=":n3_5_5_0" index="0" speed="13.89" length="14.40" shape="507.20,301.60 492.80,301.60"/>
    </edge>
    <edge id=":n3_5_6" function="internal">
        <lane id=":n3_5_6_0" index="0" speed="8.00" length="14.19" shape="507.20,301.60 503.35,301.05 500.60,299.40 498.95,296.65 498.40,292.80"/>
    </edge>
    <edge id=":n3_5_7" function="internal">
        <lane id=":n3_5_7_0" index="0" speed="3.65" length="4.67" shape="507.20,301.60 506.00,300.80 505.60,300.00 506.00,299.20 507.20,298.40"/>
    </edge>
    <edge id=":n3_5_8" function="internal">
        <lane id=":n3_5_8_0" index="0" speed="6.51" length="9.03" shape="501.60,292.80 501.95,295.25 503.00,297.00 504.75,298.05 507.20,298.40"/>
    </edge>
    <edge id=":n3_5_9" function="internal">
        <lane id=":n3_5_9_0" index="0" speed="13.89" length="14.40" shape="501.60,292.80 501.60,307.20"/>
    </edge>
    <edge id=":n3_5_10" function="internal">
        <lane id=":n3_5_10_0" index="0" speed="8.00" length="4.07" shape="501.60,292.80 501.05,296.65 500.96,296.80"/>
    </edge>
    <edge id=":n3_5_11" function="internal">
        <lane id=":n3_5_11_0" index="0" speed="3.65" length="1.44" shape="501.60,292.80 500.80,294.00"/>
    </edge>
    <edge id=":n3_5_18" function="internal">
        <lane id=":n3_5_18_0" index="0" speed="8.00" length="10.13" shape="500.96,296.80 499.40,299.40 496.65,301.05 492.80,301.60"/>
    </edge>
    <edge id=":n3_5_19" function="internal">
        <lane id=":n3_5_19_0" index="0" speed="3.65" length="3.23" shape="500.80,294.00 500.00,294.40 499.20,294.00 498.40,292.80"/>
    </edge>
    <edge id=":n3_5_12" function="internal">
        <lane id=":n3_5_12_0" index="0" speed="6.51" length="9.03" shape="492.80,298.40 495.25,298.05 497.00,297.00 498.05,295.25 498.40,292.80"/>
    </edge>
    <edge id=":n3_5_13" function="internal">
        <lane id=":n3_5_13_0" index="0" speed="13.89" length="14.40" shape="492.80,298.40 507.20,298.40"/>
    </edge>
    <edge id=":n3_5_14" function="internal">
        <lane id=":n3_5_14_0" index="0" speed="8.00" length="14.19" shape="492.80,298.40 496.65,298.95 499.40,300.60 501.05,303.35 501.60,307.20"/>
    </edge>
    <edge id=":n3_5_15" function="internal">
        <lane id=":n3_5_15_0" index="0" speed="3.65" length="4.67" shape="492.80,298.40 494.00,299.20 494.40,300.00 494.00,300.80 492.80,301.60"/>
    </edge>
    <edge id=":n3_6_0" function="internal">
        <lane id=":n3_6_0_0" index="0" speed="6.51" length="9.03" shape="598.40,307.20 598.05,304.75 597.00,303.00 595.25,301.95 592.80,301.60"/>
    </edge>
    <edge id=":n3_6_1" function="internal">
        <lane id=":n3_6_1_0" index="0" speed="13.89" length="14.40" shape="598.40,307.20 598.40,292.80"/>
    </edge>
    <edge id=":n3_6_2" function="internal">
        <lane id=":n3_6_2_0" index="0" speed="3.65" length="1.44" shape="598.40,307.20 599.20,306.00"/>
    </edge>
    <edge id=":n3_6_9" function="internal">
        <lane id=":n3_6_9_0" index="0" speed="3.65" length="3.23" shape="599.20,306.00 600.00,305.60 600.80,306.00 601.60,307.20"/>
    </edge>
    <edge id=":n3_6_3" function="internal">
        <lane id=":n3_6_3_0" index="0" speed="13.89" length="14.40" shape="601.60,292.80 601.60,307.20"/>
    </edge>
    <edge id=":n3_6_4" function="internal">
        <lane id=":n3_6_4_0" index="0" speed="8.00" length="4.07" shape="601.60,292.80 601.05,296.65 600.96,296.80"/>
    </edge>
    <edge id=":n3_6_5" function="internal">
        <lane id=":n3_6_5_0" index="0" speed="3.65" length="1.44" shape="601.60,292.80 600.80,294.00"/>
    </edge>
    <edge id=":n3_6_10" function="internal">
        <lane id=":n3_6_10_0" index="0" speed="8.00" length="10.13" shape="600.96,296.80 599.40,299.40 596.65,301.05 592.80,301.60"/>
    </edge>
    <edge id=":n3_6_11" function="internal">
        <lane id=":n3_6_11_0" index="0" speed="3.65" length="3.23" shape="600.80,294.00 600.00,294.40 599.20,294.00 598.40,292.80"/>
    </edge>
    <edge id=":n3_6_6" function="internal">
        <lane id=":n3_6_6_0" index="0" speed="6.51" length="9.03" shape="592.80,298.40 595.25,298.05 597.00,297.00 598.05,295.25 598.40,292.80"/>
    </edge>
    <edge id=":n3_6_7" function="internal">
        <lane id=":n3_6_7_0" index="0" speed="8.00" length="14.19" shape="592.80,298.40 596.65,298.95 599.40,300.60 601.05,303.35 601.60,307.20"/>
    </edge>
    <edge id=":n3_6_8" function="internal">
        <lane id=":n3_6_8_0" index="0" speed="3.65" length="4.67" shape="592.80,298.40 594.00,299.20 594.40,300.00 594.00,300.80 592.80,301.60"/>
    </edge>
    <edge id=":n4_0_0" function="internal">
        <lane id=":n4_0_0_0" index="0" speed="13.89" length="11.20" shape="-1.60,407.20 -1.60,396.00"/>
    </edge>
    <edge id=":n4_0_1" function="internal">
        <lane id=":n4_0_1_0" index="0" speed="3.65" length="1.44" shape="-1.60,407.20 -0.80,406.00"/>
    </edge>
    <edge id=":n4_0_6" function="internal">
        <lane id=":n4_0_6_0" index="0" speed="3.65" length="3.23" shape="-0.80,406.00 0.00,405.60 0.80,406.00 1.60,407.20"/>
    </edge>
    <edge id=":n4_0_2" function="internal">
        <lane id=":n4_0_2_0" index="0" speed="6.51" length="9.03" shape="7.20,401.60 4.75,401.95 3.00,403.00 1.95,404.75 1.60,407.20"/>
    </edge>
    <edge id=":n4_0_3" function="internal">
        <lane id=":n4_0_3_0" index="0" speed="7.33" length="11.73" shape="7.20,401.60 3.35,401.25 0.60,400.20 -1.05,398.45 -1.60,396.00"/>
    </edge>
    <edge id=":n4_0_4" function="internal">
        <lane id=":n4_0_4_0" index="0" speed="13.89" length="11.20" shape="1.60,396.00 1.60,407.20"/>
    </edge>
    <edge id=":n4_0_5" function="internal">
        <lane id=":n4_0_5_0" index="0" speed="3.65" length="1.44" shape="1.60,396.00 0.80,397.20"/>
    </edge>
    <edge id=":n4_0_7" function="internal">
        <lane id=":n4_0_7_0" index="0" speed="3.65" length="3.23" shape="0.80,397.20 0.00,397.60 -0.80,397.20 -1.60,396.00"/>
    </edge>
    <edge id=":n4_1_0" function="internal">
        <lane id=":n4_1_0_0" index="0" speed="6.51" length="9.03" shape="98.40,407.20 98.05,404.75 97.00,403.00 95.25,401.95 92.80,401.60"/>
    </edge>
    <edge id=":n4_1_1" function="internal">
        <lane id=":n4_1_1_0" index="0" speed="13.89" length="11.20" shape="98.40,407.20 98.40,396.00"/>
    </edge>
    <edge id=":n4_1_2" function="internal">
        <lane id=":n4_1_2_0" index="0" speed="3.65" length="1.44" shape="98.40,407.20 99.20,406.00"/>
    </edge>
    <edge id=":n4_1_9" function="internal">
        <lane id=":n4_1_9_0" index="0" speed="3.65" length="3.23" shape="99.20,406.00 100.00,405.60 100.80,406.00 101.60,407.20"/>
    </edge>
    <edge id=":n4_1_3" function="internal">
        <lane id=":n4_1_3_0" index="0" speed="6.51" length="9.03" shape="107.20,401.60 104.75,401.95 103.00,403.00 101.95,404.75 101.60,407.20"/>
    </edge>
    <edge id=":n4_1_4" function="internal">
        <lane id=":n4_1_4_0" index="0" speed="13.89" length="14.40" shape="107.20,401.60 92.80,401.60"/>
    </edge>
    <edge id=":n4_1_5" function="internal">
        <lane id=":n4_1_5_0" index="0" speed="7.33" length="11.73" shape="107.20,401.60 103.35,401.25 100.60,400.20 98.95,398.45 98.40,396.00"/>
    </edge>
    <edge id=":n4_1_6" function="internal">
        <lane id=":n4_1_6_0" index="0" speed="13.89" length="11.20" shape="101.60,396.00 101.60,407.20"/>
    </edge>
    <edge id=":n4_1_7" function="internal">
        <lane id=":n4_1_7_0" index="0" speed="7.33" length="2.51" shape="101.60,396.00 101.05,398.45"/>
    </edge>
    <edge id=":n4_1_8" function="internal">
        <lane id=":n4_1_8_0" index="0" speed="3.65" length="1.44" shape="101.60,396.00 100.80,397.20"/>
    </edge>
    <edge id=":n4_1_10" function="internal">
        <lane id=":n4_1_10_0" index="0" speed="7.33" length="9.21" shape="101.05,398.45 99.40,400.20 96.65,401.25 92.80,401.60"/>
    </edge>
    <edge id=":n4_1_11" function="internal">
        <lane id=":n4_1_11_0" index="0" speed="3.65" length="3.23" shape="100.80,397.20 100.00,397.60 99.20,397.20 98.40,396.00"/>
    </edge>
    <edge id=":n4_2_0" function="internal">
        <lane id=":n4_2_0_0" index="0" speed="6.51" length="9.03" shape="198.40,407.20 198.05,404.75 197.00,403.00 195.25,401.95 192.80,401.60"/>
    </edge>
    <edge id=":n4_2_1" function="internal">
        <lane id=":n4_2_1_0" index="0" speed="13.89" length="11.20" shape="198.40,407.20 198.40,396.00"/>
    </edge>
    <edge id=":n4_2_2" function="internal">
        <lane id=":n4_2_2_0" index="0" speed="3.65" length="1.44" shape="198.40,407.20 199.20,406.00"/>
    </edge>
    <edge id=":n4_2_9" function="internal">
        <lane id=":n4_2_9_0" index="0" speed="3.65" length="3.23" shape="199.20,406.00 200.00,405.60 200.80,406.00 201.60,407.20"/>
    </edge>
    <edge id=":n4_2_3" function="internal">
        <lane id=":n4_2_3_0" index="0" speed="6.51" length="9.03" shape="207.20,401.60 204.75,401.95 203.00,403.00 201.95,404.75 201.60,407.20"/>
    </edge>
    <edge id=":n4_2_4" function="internal">
        <lane id=":n4_2_4_0" index="0" speed="13.89" length="14.40" shape="207.20,401.60 192.80,401.60"/>
    </edge>
    <edge id=":n4_2_5" function="internal">
        <lane id=":n4_2_5_0" index="0" speed="7.33" length="11.73" shape="207.20,401.60 203.35,401.25 200.60,400.20 198.95,398.45 198.40,396.00"/>
    </edge>
    <edge id=":n4_2_6" function="internal">
        <lane id=":n4_2_6_0" index="0" speed="13.89" length="11.20" shape="201.60,396.00 201.60,407.20"/>
    </edge>
    <edge id=":n4_2_7" function="internal">
        <lane id=":n4_2_7_0" index="0" speed="7.33" length="2.51" shape="201.60,396.00 201.05,398.45"/>
    </edge>
    <edge id=":n4_2_8" function="internal">
        <lane id=":n4_2_8_0" index="0" speed="3.65" length="1.44" shape="201.60,396.00 200.80,397.20"/>
    </edge>
    <edge id=":n4_2_10" function="internal">
        <lane id=":n4_2_10_0" index="0" speed="7.33" length="9.21" shape="201.05,398.45 199.40,400.20 196.65,401.25 192.80,401.60"/>
    </edge>
    <edge id=":n4_2_11" function="internal">
        <lane id=":n4_2_11_0" index="0" speed="3.65" length="3.23" shape="200.80,397.20 200.00,397.60 199.20,397.20 198.40,396.00"/>
    </edge>
    <edge id=":n4_3_0" function="internal">
        <lane id=":n4_3_0_0" index="0" speed="6.51" length="9.03" shape="307.20,401.60 304.75,401.95 303.00,403.00 301.95,404.75 301.60,407.20"/>
    </edge>
    <edge id=":n4_3_1" function="internal">
        <lane id=":n4_3_1_0" index="0" speed="13.89" length="11.20" shape="307.20,401.60 296.00,401.60"/>
    </edge>
    <edge id=":n4_3_2" function="internal">
        <lane id=":n4_3_2_0" index="0" speed="13.89" length="11.20" shape="301.60,396.00 301.60,407.20"/>
    </edge>
    <edge id=":n4_3_3" function="internal">
        <lane id=":n4_3_3_0" index="0" speed="6.51" length="4.11" shape="301.60,396.00 301.25,398.45 300.41,399.85"/>
    </edge>
    <edge id=":n4_3_4" function="internal">
        <lane id=":n4_3_4_0" index="0" speed="6.51" length="4.93" shape="300.41,399.85 300.20,400.20 298.45,401.25 296.00,401.60"/>
    </edge>
    <edge id=":n4_4_0" function="internal">
        <lane id=":n4_4_0_0" index="0" speed="6.51" length="9.03" shape="398.40,407.20 398.05,404.75 397.00,403.00 395.25,401.95 392.80,401.60"/>
    </edge>
    <edge id=":n4_4_1" function="internal">
        <lane id=":n4_4_1_0" index="0" speed="13.89" length="11.20" shape="398.40,407.20 398.40,396.00"/>
    </edge>
    <edge id=":n4_4_2" function="internal">
        <lane id=":n4_4_2_0" index="0" speed="3.65" length="1.44" shape="398.40,407.20 399.20,406.00"/>
    </edge>
    <edge id=":n4_4_9" function="internal">
        <lane id=":n4_4_9_0" index="0" speed="3.65" length="3.23" shape="399.20,406.00 400.00,405.60 400.80,406.00 401.60,407.20"/>
    </edge>
    <edge id=":n4_4_3" function="internal">
        <lane id=":n4_4_3_0" index="0" speed="6.51" length="9.03" shape="407.20,401.60 404.75,401.95 403.00,403.00 401.95,404.75 401.60,407.20"/>
    </edge>
    <edge id=":n4_4_4" function="internal">
        <lane id=":n4_4_4_0" index="0" speed="13.89" length="14.40" shape="407.20,401.60 392.80,401.60"/>
    </edge>
    <edge id=":n4_4_5" function="internal">
        <lane id=":n4_4_5_0" index="0" speed="7.33" length="11.73" shape="407.20,401.60 403.35,401.25 400.60,400.20 398.95,398.45 398.40,396.00"/>
    </edge>
    <edge id=":n4_4_6" function="internal">
        <lane id=":n4_4_6_0" index="0" speed="13.89" length="11.20" shape="401.60,396.00 401.60,407.20"/>
    </edge>
    <edge id=":n4_4_7" function="internal">
        <lane id=":n4_4_7_0" index="0" speed="7.33" length="2.51" shape="401.60,396.00 401.05,398.45"/>
    </edge>
    <edge id=":n4_4_8" function="internal">
        <lane id=":n4_4_8_0" index="0" speed="3.65" length="1.44" shape="401.60,396.00 400.80,397.20"/>
    </edge>
    <edge id=":n4_4_10" function="internal">
        <lane id=":n4_4_10_0" index="0" speed="7.33" length="9.21" shape="401.05,398.45 399.40,400.20 396.65,401.25 392.80,401.60"/>
    </edge>
    <edge id=":n4_4_11" function="internal">
        <lane id=":n4_4_11_0" index="0" speed="3.65" length="3.23" shape="400.80,397.20 400.00,397.60 399.20,397.20 398.40,396.00"/>
    </edge>
    <edge id=":n4_5_0" function="internal">
        <lane id=":n4_5_0_0" index="0" speed="6.51" length="9.03" shape="498.40,407.20 498.05,404.75 497.00,403.00 495.25,401.95 492.80,401.60"/>
    </edge>
    <edge id=":n4_5_1" function="internal">
        <lane id=":n4_5_1_0" index="0" speed="13.89" length="11.20" shape="498.40,407.20 498.40,396.00"/>
    </edge>
    <edge id=":n4_5_2" function="internal">
        <lane id=":n4_5_2_0" index="0" speed="3.65" length="1.44" shape="498.40,407.20 499.20,406.00"/>
    </edge>
    <edge id=":n4_5_9" function="internal">
        <lane id=":n4_5_9_0" index="0" speed="3.65" length="3.23" shape="499.20,406.00 500.00,405.60 500.80,406.00 501.60,407.20"/>
    </edge>
    <edge id=":n4_5_3" function="internal">
        <lane id=":n4_5_3_0" index="0" speed="6.51" length="9.03" shape="507.20,401.60 504.75,401.95 503.00,403.00 501.95,404.75 501.60,407.20"/>
    </edge>
    <edge id=":n4_5_4" function="internal">
        <lane id=":n4_5_4_0" index="0" speed="13.89" length="14.40" shape="507.20,401.60 492.80,401.60"/>
    </edge>
    <edge id=":n4_5_5" function="internal">
        <lane id=":n4_5_5_0" index="0" speed="7.33" length="11.73" shape="507.20,401.60 503.35,401.25 500.60,400.20 498.95,398.45 498.40,396.00"/>
    </edge>
    <edge id=":n4_5_6" function="internal">
        <lane id=":n4_5_6_0" index="0" speed="13.89" length="11.20" shape="501.60,396.00 501.60,407.20"/>
    </edge>
    <edge id=":n4_5_7" function="internal">
        <lane id=":n4_5_7_0" index="0" speed="7.33" length="2.51" shape="501.60,396.00 501.05,398.45"/>
    </edge>
    <edge id=":n4_5_8" function="internal">
        <lane id=":n4_5_8_0" index="0" speed="3.65" length="1.44" shape="501.60,396.00 500.80,397.20"/>
    </edge>
    <edge id=":n4_5_10" function="internal">
        <lane id=":n4_5_10_0" index="0" speed="7.33" length="9.21" shape="501.05,398.45 499.40,400.20 496.65,401.25 492.80,401.60"/>
    </edge>
    <edge id=":n4_5_11" function="internal">
        <lane id=":n4_5_11_0" index="0" speed="3.65" length="3.23" shape="500.80,397.20 500.00,397.60 499.20,397.20 498.40,396.00"/>
    </edge>
    <edge id=":n4_6_0" function="internal">
        <lane id=":n4_6_0_0" index="0" speed="6.51" length="9.03" shape="598.40,407.20 598.05,404.75 597.00,403.00 595.25,401.95 592.80,401.60"/>
    </edge>
    <edge id=":n4_6_1" function="internal">
        <lane id=":n4_6_1_0" index="0" speed="13.89" length="11.20" shape="598.40,407.20 598.40,396.00"/>
    </edge>
    <edge id=":n4_6_2" function="internal">
        <lane id=":n4_6_2_0" index="0" speed="3.65" length="1.44" shape="598.40,407.20 599.20,406.00"/>
    </edge>
    <edge id=":n4_6_6" function="internal">
        <lane id=":n4_6_6_0" index="0" speed="3.65" length="3.23" shape="599.20,406.00 600.00,405.60 600.80,406.00 601.60,407.20"/>
    </edge>
    <edge id=":n4_6_3" function="internal">
        <lane id=":n4_6_3_0" index="0" speed="13.89" length="11.20" shape="601.60,396.00 601.60,407.20"/>
    </edge>
    <edge id=":n4_6_4" function="internal">
        <lane id=":n4_6_4_0" index="0" speed="7.33" length="2.51" shape="601.60,396.00 601.05,398.45"/>
    </edge>
    <edge id=":n4_6_5" function="internal">
        <lane id=":n4_6_5_0" index="0" speed="3.65" length="1.44" shape="601.60,396.00 600.80,397.20"/>
    </edge>
    <edge id=":n4_6_7" function="internal">
        <lane id=":n4_6_7_0" index="0" speed="7.33" length="9.21" shape="601.05,398.45 599.40,400.20 596.65,401.25 592.80,401.60"/>
    </edge>
    <edge id=":n4_6_8" function="internal">
        <lane id=":n4_6_8_0" index="0" speed="3.65" length="3.23" shape="600.80,397.20 600.00,397.60 599.20,397.20 598.40,396.00"/>
    </edge>
    <edge id=":n5_0_0" function="internal">
        <lane id=":n5_0_0_0" index="0" speed="6.08" length="7.74" shape="3.20,501.60 1.10,501.30 -0.40,500.40 -1.30,498.90 -1.60,496.80"/>
    </edge>
    <edge id=":n5_0_1" function="internal">
        <lane id=":n5_0_1_0" index="0" speed="3.90" length="2.58" shape="1.60,496.80 1.70,497.50 2.00,498.00 2.50,498.30 3.20,498.40"/>
    </edge>
    <edge id=":n5_1_0" function="internal">
        <lane id=":n5_1_0_0" index="0" speed="13.89" length="14.40" shape="107.20,501.60 92.80,501.60"/>
    </edge>
    <edge id=":n5_1_1" function="internal">
        <lane id=":n5_1_1_0" index="0" speed="8.00" length="4.07" shape="107.20,501.60 103.35,501.05 103.20,500.96"/>
    </edge>
    <edge id=":n5_1_2" function="internal">
        <lane id=":n5_1_2_0" index="0" speed="3.65" length="1.44" shape="107.20,501.60 106.00,500.80"/>
    </edge>
    <edge id=":n5_1_9" function="internal">
        <lane id=":n5_1_9_0" index="0" speed="8.00" length="10.13" shape="103.20,500.96 100.60,499.40 98.95,496.65 98.40,492.80"/>
    </edge>
    <edge id=":n5_1_10" function="internal">
        <lane id=":n5_1_10_0" index="0" speed="3.65" length="3.23" shape="106.00,500.80 105.60,500.00 106.00,499.20 107.20,498.40"/>
    </edge>
    <edge id=":n5_1_3" function="internal">
        <lane id=":n5_1_3_0" index="0" speed="6.51" length="9.03" shape="101.60,492.80 101.95,495.25 103.00,497.00 104.75,498.05 107.20,498.40"/>
    </edge>
    <edge id=":n5_1_4" function="internal">
        <lane id=":n5_1_4_0" index="0" speed="8.00" length="14.19" shape="101.60,492.80 101.05,496.65 99.40,499.40 96.65,501.05 92.80,501.60"/>
    </edge>
    <edge id=":n5_1_5" function="internal">
        <lane id=":n5_1_5_0" index="0" speed="3.65" length="4.67" shape="101.60,492.80 100.80,494.00 100.00,494.40 99.20,494.00 98.40,492.80"/>
    </edge>
    <edge id=":n5_1_6" function="internal">
        <lane id=":n5_1_6_0" index="0" speed="6.51" length="9.03" shape="92.80,498.40 95.25,498.05 97.00,497.00 98.05,495.25 98.40,492.80"/>
    </edge>
    <edge id=":n5_1_7" function="internal">
        <lane id=":n5_1_7_0" index="0" speed="13.89" length="14.40" shape="92.80,498.40 107.20,498.40"/>
    </edge>
    <edge id=":n5_1_8" function="internal">
        <lane id=":n5_1_8_0" index="0" speed="3.65" length="1.44" shape="92.80,498.40 94.00,499.20"/>
    </edge>
    <edge id=":n5_1_11" function="internal">
        <lane id=":n5_1_11_0" index="0" speed="3.65" length="3.23" shape="94.00,499.20 94.40,500.00 94.00,500.80 92.80,501.60"/>
    </edge>
    <edge id=":n5_2_0" function="internal">
        <lane id=":n5_2_0_0" index="0" speed="13.89" length="14.40" shape="207.20,501.60 192.80,501.60"/>
    </edge>
    <edge id=":n5_2_1" function="internal">
        <lane id=":n5_2_1_0" index="0" speed="8.00" length="4.07" shape="207.20,501.60 203.35,501.05 203.20,500.96"/>
    </edge>
    <edge id=":n5_2_2" function="internal">
        <lane id=":n5_2_2_0" index="0" speed="3.65" length="1.44" shape="207.20,501.60 206.00,500.80"/>
    </edge>
    <edge id=":n5_2_9" function="internal">
        <lane id=":n5_2_9_0" index="0" speed="8.00" length="10.13" shape="203.20,500.96 200.60,499.40 198.95,496.65 198.40,492.80"/>
    </edge>
    <edge id=":n5_2_10" function="internal">
        <lane id=":n5_2_10_0" index="0" speed="3.65" length="3.23" shape="206.00,500.80 205.60,500.00 206.00,499.20 207.20,498.40"/>
    </edge>
    <edge id=":n5_2_3" function="internal">
        <lane id=":n5_2_3_0" index="0" speed="6.51" length="9.03" shape="201.60,492.80 201.95,495.25 203.00,497.00 204.75,498.05 207.20,498.40"/>
    </edge>
    <edge id=":n5_2_4" function="internal">
        <lane id=":n5_2_4_0" index="0" speed="8.00" length="14.19" shape="201.60,492.80 201.05,496.65 199.40,499.40 196.65,501.05 192.80,501.60"/>
    </edge>
    <edge id=":n5_2_5" function="internal">
        <lane id=":n5_2_5_0" index="0" speed="3.65" length="4.67" shape="201.60,492.80 200.80,494.00 200.00,494.40 199.20,494.00 198.40,492.80"/>
    </edge>
    <edge id=":n5_2_6" function="internal">
        <lane id=":n5_2_6_0" index="0" speed="6.51" length="9.03" shape="192.80,498.40 195.25,498.05 197.00,497.00 198.05,495.25 198.40,492.80"/>
    </edge>
    <edge id=":n5_2_7" function="internal">
        <lane id=":n5_2_7_0" index="0" speed="13.89" length="14.40" shape="192.80,498.40 207.20,498.40"/>
    </edge>
    <edge id=":n5_2_8" function="internal">
        <lane id=":n5_2_8_0" index="0" speed="3.65" length="1.44" shape="192.80,498.40 194.00,499.20"/>
    </edge>
    <edge id=":n5_2_11" function="internal">
        <lane id=":n5_2_11_0" index="0" speed="3.65" length="3.23" shape="194.00,499.20 194.40,500.00 194.00,500.80 192.80,501.60"/>
    </edge>
    <edge id=":n5_3_0" function="internal">
        <lane id=":n5_3_0_0" index="0" speed="13.89" length="11.20" shape="307.20,501.60 296.00,501.60"/>
    </edge>
    <edge id=":n5_3_1" function="internal">
        <lane id=":n5_3_1_0" index="0" speed="3.65" length="1.44" shape="307.20,501.60 306.00,500.80"/>
    </edge>
    <edge id=":n5_3_6" function="internal">
        <lane id=":n5_3_6_0" index="0" speed="3.65" length="3.23" shape="306.00,500.80 305.60,500.00 306.00,499.20 307.20,498.40"/>
    </edge>
    <edge id=":n5_3_2" function="internal">
        <lane id=":n5_3_2_0" index="0" speed="6.51" length="9.03" shape="301.60,492.80 301.95,495.25 303.00,497.00 304.75,498.05 307.20,498.40"/>
    </edge>
    <edge id=":n5_3_3" function="internal">
        <lane id=":n5_3_3_0" index="0" speed="7.33" length="11.73" shape="301.60,492.80 301.25,496.65 300.20,499.40 298.45,501.05 296.00,501.60"/>
    </edge>
    <edge id=":n5_3_4" function="internal">
        <lane id=":n5_3_4_0" index="0" speed="13.89" length="11.20" shape="296.00,498.40 307.20,498.40"/>
    </edge>
    <edge id=":n5_3_5" function="internal">
        <lane id=":n5_3_5_0" index="0" speed="3.65" length="1.44" shape="296.00,498.40 297.20,499.20"/>
    </edge>
    <edge id=":n5_3_7" function="internal">
        <lane id=":n5_3_7_0" index="0" speed="3.65" length="3.23" shape="297.20,499.20 297.60,500.00 297.20,500.80 296.00,501.60"/>
    </edge>
    <edge id=":n5_4_0" function="internal">
        <lane id=":n5_4_0_0" index="0" speed="13.89" length="14.40" shape="407.20,501.60 392.80,501.60"/>
    </edge>
    <edge id=":n5_4_1" function="internal">
        <lane id=":n5_4_1_0" index="0" speed="8.00" length="4.07" shape="407.20,501.60 403.35,501.05 403.20,500.96"/>
    </edge>
    <edge id=":n5_4_2" function="internal">
        <lane id=":n5_4_2_0" index="0" speed="3.65" length="1.44" shape="407.20,501.60 406.00,500.80"/>
    </edge>
    <edge id=":n5_4_9" function="internal">
        <lane id=":n5_4_9_0" index="0" speed="8.00" length="10.13" shape="403.20,500.96 400.60,499.40 398.95,496.65 398.40,492.80"/>
    </edge>
    <edge id=":n5_4_10" function="internal">
        <lane id=":n5_4_10_0" index="0" speed="3.65" length="3.23" shape="406.00,500.80 405.60,500.00 406.00,499.20 407.20,498.40"/>
    </edge>
    <edge id=":n5_4_3" function="internal">
        <lane id=":n5_4_3_0" index="0" speed="6.51" length="9.03" shape="401.60,492.80 401.95,495.25 403.00,497.00 404.75,498.05 407.20,498.40"/>
    </edge>
    <edge id=":n5_4_4" function="internal">
        <lane id=":n5_4_4_0" index="0" speed="8.00" length="14.19" shape="401.60,492.80 401.05,496.65 399.40,499.40 396.65,501.05 392.80,501.60"/>
    </edge>
    <edge id=":n5_4_5" function="internal">
        <lane id=":n5_4_5_0" index="0" speed="3.65" length="4.67" shape="401.60,492.80 400.80,494.00 400.00,494.40 399.20,494.00 398.40,492.80"/>
    </edge>
    <edge id=":n5_4_6" function="internal">
        <lane id=":n5_4_6_0" index="0" speed="6.51" length="9.03" shape="392.80,498.40 395.25,498.05 397.00,497.00 398.05,495.25 398.40,492.80"/>
    </edge>
    <edge id=":n5_4_7" function="internal">
        <lane id=":n5_4_7_0" index="0" speed="13.89" length="14.40" shape="392.80,498.40 407.20,498.40"/>
    </edge>
    <edge id=":n5_4_8" function="internal">
        <lane id=":n5_4_8_0" index="0" speed="3.65" length="1.44" shape="392.80,498.40 394.00,499.20"/>
    </edge>
    <edge id=":n5_4_11" function="internal">
        <lane id=":n5_4_11_0" index="0" speed="3.65" length="3.23" shape="394.00,499.20 394.40,500.00 394.00,500.80 392.80,501.60"/>
    </edge>
    <edge id=":n5_5_0" function="internal">
        <lane id=":n5_5_0_0" index="0" speed="13.89" length="14.40" shape="507.20,501.60 492.80,501.60"/>
    </edge>
    <edge id=":n5_5_1" function="internal">
        <lane id=":n5_5_1_0" index="0" speed="8.00" length="4.07" shape="507.20,501.60 503.35,501.05 503.20,500.96"/>
    </edge>
    <edge id=":n5_5_2" function="internal">
        <lane id=":n5_5_2_0" index="0" speed="3.65" length="1.44" shape="507.20,501.60 506.00,500.80"/>
    </edge>
    <edge id=":n5_5_9" function="internal">
        <lane id=":n5_5_9_0" index="0" speed="8.00" length="10.13" shape="503.20,500.96 500.60,499.40 498.95,496.65 498.40,492.80"/>
    </edge>
    <edge id=":n5_5_10" function="internal">
        <lane id=":n5_5_10_0" index="0" speed="3.65" length="3.23" shape="506.00,500.80 505.60,500.00 506.00,499.20 507.20,498.40"/>
    </edge>
    <edge id=":n5_5_3" function="internal">
        <lane id=":n5_5_3_0" index="0" speed="6.51" length="9.03" shape="501.60,492.80 501.95,495.25 503.00,497.00 504.75,498.05 507.20,498.40"/>
    </edge>
    <edge id=":n5_5_4" function="internal">
        <lane id=":n5_5_4_0" index="0" speed="8.00" length="14.19" shape="501.60,492.80 501.05,496.65 499.40,499.40 496.65,501.05 492.80,501.60"/>
    </edge>
    <edge id=":n5_5_5" function="internal">
        <lane id=":n5_5_5_0" index="0" speed="3.65" length="4.67" shape="501.60,492.80 500.80,494.00 500.00,494.40 499.20,494.00 498.40,492.80"/>
    </edge>
    <edge id=":n5_5_6" function="internal">
        <lane id=":n5_5_6_0" index="0" speed="6.51" length="9.03" shape="492.80,498.40 495.25,498.05 497.00,497.00 498.05,495.25 498.40,492.80"/>
    </edge>
    <edge id=":n5_5_7" function="internal">
        <lane id=":n5_5_7_0" index="0" speed="13.89" length="14.40" shape="492.80,498.40 507.20,498.40"/>
    </edge>
    <edge id=":n5_5_8" function="internal">
        <lane id=":n5_5_8_0" index="0" speed="3.65" length="1.44" shape="492.80,498.40 494.00,499.20"/>
    </edge>
    <edge id=":n5_5_11" function="internal">
        <lane id=":n5_5_11_0" index="0" speed="3.65" length="3.23" shape="494.00,499.20 494.40,500.00 494.00,500.80 492.80,501.60"/>
    </edge>
    <edge id=":n5_6_0" function="internal">
        <lane id=":n5_6_0_0" index="0" speed="6.08" length="7.74" shape="601.60,496.80 601.30,498.90 600.40,500.40 598.90,501.30 596.80,501.60"/>
    </edge>
    <edge id=":n5_6_1" function="internal">
        <lane id=":n5_6_1_0" index="0" speed="3.90" length="2.58" shape="596.80,498.40 597.50,498.30 598.00,498.00 598.30,497.50 598.40,496.80"/>
    </edge>

    <edge id="n0_0_to_n0_1" from="n0_0" to="n0_1" priority="1">
        <lane id="n0_0_to_n0_1_0" index="0" speed="13.89" length="89.60" shape="3.20,-1.60 92.80,-1.60"/>
    </edge>
    <edge id="n0_0_to_n1_0" from="n0_0" to="n1_0" priority="1">
        <lane id="n0_0_to_n1_0_0" index="0" speed="13.89" length="89.60" shape="1.60,3.20 1.60,92.80"/>
    </edge>
    <edge id="n0_1_to_n0_0" from="n0_1" to="n0_0" priority="1">
        <lane id="n0_1_to_n0_0_0" index="0" speed="13.89" length="89.60" shape="92.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="n0_1_to_n0_2" from="n0_1" to="n0_2" priority="1">
        <lane id="n0_1_to_n0_2_0" index="0" speed="13.89" length="85.60" shape="107.20,-1.60 192.80,-1.60"/>
    </edge>
    <edge id="n0_1_to_n1_1" from="n0_1" to="n1_1" priority="1">
        <lane id="n0_1_to_n1_1_0" index="0" speed="13.89" length="85.60" shape="101.60,7.20 101.60,92.80"/>
    </edge>
    <edge id="n0_2_to_n0_1" from="n0_2" to="n0_1" priority="1">
        <lane id="n0_2_to_n0_1_0" index="0" speed="13.89" length="85.60" shape="192.80,1.60 107.20,1.60"/>
    </edge>
    <edge id="n0_2_to_n0_3" from="n0_2" to="n0_3" priority="1">
        <lane id="n0_2_to_n0_3_0" index="0" speed="13.89" length="88.80" shape="207.20,-1.60 296.00,-1.60"/>
    </edge>
    <edge id="n0_2_to_n1_2" from="n0_2" to="n1_2" priority="1">
        <lane id="n0_2_to_n1_2_0" index="0" speed="13.89" length="85.60" shape="201.60,7.20 201.60,92.80"/>
    </edge>
    <edge id="n0_3_to_n0_2" from="n0_3" to="n0_2" priority="1">
        <lane id="n0_3_to_n0_2_0" index="0" speed="13.89" length="88.80" shape="296.00,1.60 207.20,1.60"/>
    </edge>
    <edge id="n0_3_to_n0_4" from="n0_3" to="n0_4" priority="1">
        <lane id="n0_3_to_n0_4_0" index="0" speed="13.89" length="85.60" shape="307.20,-1.60 392.80,-1.60"/>
    </edge>
    <edge id="n0_3_to_n1_3" from="n0_3" to="n1_3" priority="1">
        <lane id="n0_3_to_n1_3_0" index="0" speed="13.89" length="85.60" shape="301.60,7.20 301.60,92.80"/>
    </edge>
    <edge id="n0_4_to_n0_3" from="n0_4" to="n0_3" priority="1">
        <lane id="n0_4_to_n0_3_0" index="0" speed="13.89" length="85.60" shape="392.80,1.60 307.20,1.60"/>
    </edge>
    <edge id="n0_4_to_n0_5" from="n0_4" to="n0_5" priority="1">
        <lane id="n0_4_to_n0_5_0" index="0" speed="13.89" length="85.60" shape="407.20,-1.60 492.80,-1.60"/>
    </edge>
    <edge id="n0_4_to_n1_4" from="n0_4" to="n1_4" priority="1">
        <lane id="n0_4_to_n1_4_0" index="0" speed="13.89" length="85.60" shape="401.60,7.20 401.60,92.80"/>
    </edge>
    <edge id="n0_5_to_n0_4" from="n0_5" to="n0_4" priority="1">
        <lane id="n0_5_to_n0_4_0" index="0" speed="13.89" length="85.60" shape="492.80,1.60 407.20,1.60"/>
    </edge>
    <edge id="n0_5_to_n0_6" from="n0_5" to="n0_6" priority="1">
        <lane id="n0_5_to_n0_6_0" index="0" speed="13.89" length="89.60" shape="507.20,-1.60 596.80,-1.60"/>
    </edge>
    <edge id="n0_5_to_n1_5" from="n0_5" to="n1_5" priority="1">
        <lane id="n0_5_to_n1_5_0" index="0" speed="13.89" length="85.60" shape="501.60,7.20 501.60,92.80"/>
    </edge>
    <edge id="n0_6_to_n0_5" from="n0_6" to="n0_5" priority="1">
        <lane id="n0_6_to_n0_5_0" index="0" speed="13.89" length="89.60" shape="596.80,1.60 507.20,1.60"/>
    </edge>
    <edge id="n0_6_to_n1_6" from="n0_6" to="n1_6" priority="1">
        <lane id="n0_6_to_n1_6_0" index="0" speed="13.89" length="89.60" shape="601.60,3.20 601.60,92.80"/>
    </edge>
    <edge id="n1_0_to_n0_0" from="n1_0" to="n0_0" priority="1">
        <lane id="n1_0_to_n0_0_0" index="0" speed="13.89" length="89.60" shape="-1.60,92.80 -1.60,3.20"/>
    </edge>
    <edge id="n1_0_to_n1_1" from="n1_0" to="n1_1" priority="1">
        <lane id="n1_0_to_n1_1_0" index="0" speed="13.89" length="85.60" shape="7.20,98.40 92.80,98.40"/>
    </edge>
    <edge id="n1_0_to_n2_0" from="n1_0" to="n2_0" priority="1">
        <lane id="n1_0_to_n2_0_0" index="0" speed="13.89" length="88.80" shape="1.60,104.00 1.60,192.80"/>
    </edge>
    <edge id="n1_1_to_n0_1" from="n1_1" to="n0_1" priority="1">
        <lane id="n1_1_to_n0_1_0" index="0" speed="13.89" length="85.60" shape="98.40,92.80 98.40,7.20"/>
    </edge>
    <edge id="n1_1_to_n1_2" from="n1_1" to="n1_2" priority="1">
        <lane id="n1_1_to_n1_2_0" index="0" speed="13.89" length="85.60" shape="107.20,98.40 192.80,98.40"/>
    </edge>
    <edge id="n1_1_to_n2_1" from="n1_1" to="n2_1" priority="1">
        <lane id="n1_1_to_n2_1_0" index="0" speed="13.89" length="88.80" shape="101.60,104.00 101.60,192.80"/>
    </edge>
    <edge id="n1_2_to_n0_2" from="n1_2" to="n0_2" priority="1">
        <lane id="n1_2_to_n0_2_0" index="0" speed="13.89" length="85.60" shape="198.40,92.80 198.40,7.20"/>
    </edge>
    <edge id="n1_2_to_n1_3" from="n1_2" to="n1_3" priority="1">
        <lane id="n1_2_to_n1_3_0" index="0" speed="13.89" length="88.80" shape="207.20,98.40 296.00,98.40"/>
    </edge>
    <edge id="n1_2_to_n2_2" from="n1_2" to="n2_2" priority="1">
        <lane id="n1_2_to_n2_2_0" index="0" speed="13.89" length="88.80" shape="201.60,104.00 201.60,192.80"/>
    </edge>
    <edge id="n1_3_to_n1_4" from="n1_3" to="n1_4" priority="1">
        <lane id="n1_3_to_n1_4_0" index="0" speed="13.89" length="85.60" shape="307.20,98.40 392.80,98.40"/>
    </edge>
    <edge id="n1_3_to_n2_3" from="n1_3" to="n2_3" priority="1">
        <lane id="n1_3_to_n2_3_0" index="0" speed="13.89" length="88.80" shape="301.60,104.00 301.60,192.80"/>
    </edge>
    <edge id="n1_4_to_n0_4" from="n1_4" to="n0_4" priority="1">
        <lane id="n1_4_to_n0_4_0" index="0" speed="13.89" length="85.60" shape="398.40,92.80 398.40,7.20"/>
    </edge>
    <edge id="n1_4_to_n1_5" from="n1_4" to="n1_5" priority="1">
        <lane id="n1_4_to_n1_5_0" index="0" speed="13.89" length="85.60" shape="407.20,98.40 492.80,98.40"/>
    </edge>
    <edge id="n1_4_to_n2_4" from="n1_4" to="n2_4" priority="1">
        <lane id="n1_4_to_n2_4_0" index="0" speed="13.89" length="88.80" shape="401.60,104.00 401.60,192.80"/>
    </edge>
    <edge id="n1_5_to_n0_5" from="n1_5" to="n0_5" priority="1">
        <lane id="n1_5_to_n0_5_0" index="0" speed="13.89" length="85.60" shape="498.40,92.80 498.40,7.20"/>
    </edge>
    <edge id="n1_5_to_n1_6" from="n1_5" to="n1_6" priority="1">
        <lane id="n1_5_to_n1_6_0" index="0" speed="13.89" length="85.60" shape="507.20,98.40 592.80,98.40"/>
    </edge>
    <edge id="n1_5_to_n2_5" from="n1_5" to="n2_5" priority="1">
        <lane id="n1_5_to_n2_5_0" index="0" speed="13.89" length="88.80" shape="501.60,104.00 501.60,192.80"/>
    </edge>
    <edge id="n1_6_to_n0_6" from="n1_6" to="n0_6" priority="1">
        <lane id="n1_6_to_n0_6_0" index="0" speed="13.89" length="89.60" shape="598.40,92.80 598.40,3.20"/>
    </edge>
    <edge id="n1_6_to_n2_6" from="n1_6" to="n2_6" priority="1">
        <lane id="n1_6_to_n2_6_0" index="0" speed="13.89" length="88.80" shape="601.60,104.00 601.60,192.80"/>
    </edge>
    <edge id="n2_0_to_n1_0" from="n2_0" to="n1_0" priority="1">
        <lane id="n2_0_to_n1_0_0" index="0" speed="13.89" length="88.80" shape="-1.60,192.80 -1.60,104.00"/>
    </edge>
    <edge id="n2_0_to_n2_1" from="n2_0" to="n2_1" priority="1">
        <lane id="n2_0_to_n2_1_0" index="0" speed="13.89" length="85.60" shape="7.20,198.40 92.80,198.40"/>
    </edge>
    <edge id="n2_0_to_n3_0" from="n2_0" to="n3_0" priority="1">
        <lane id="n2_0_to_n3_0_0" index="0" speed="13.89" length="85.60" shape="1.60,207.20 1.60,292.80"/>
    </edge>
    <edge id="n2_1_to_n1_1" from="n2_1" to="n1_1" priority="1">
        <lane id="n2_1_to_n1_1_0" index="0" speed="13.89" length="88.80" shape="98.40,192.80 98.40,104.00"/>
    </edge>
    <edge id="n2_1_to_n2_0" from="n2_1" to="n2_0" priority="1">
        <lane id="n2_1_to_n2_0_0" index="0" speed="13.89" length="85.60" shape="92.80,201.60 7.20,201.60"/>
    </edge>
    <edge id="n2_1_to_n2_2" from="n2_1" to="n2_2" priority="1">
        <lane id="n2_1_to_n2_2_0" index="0" speed="13.89" length="85.60" shape="107.20,198.40 192.80,198.40"/>
    </edge>
    <edge id="n2_1_to_n3_1" from="n2_1" to="n3_1" priority="1">
        <lane id="n2_1_to_n3_1_0" index="0" speed="13.89" length="85.60" shape="101.60,207.20 101.60,292.80"/>
    </edge>
    <edge id="n2_2_to_n1_2" from="n2_2" to="n1_2" priority="1">
        <lane id="n2_2_to_n1_2_0" index="0" speed="13.89" length="88.80" shape="198.40,192.80 198.40,104.00"/>
    </edge>
    <edge id="n2_2_to_n2_1" from="n2_2" to="n2_1" priority="1">
        <lane id="n2_2_to_n2_1_0" index="0" speed="13.89" length="85.60" shape="192.80,201.60 107.20,201.60"/>
    </edge>
    <edge id="n2_2_to_n2_3" from="n2_2" to="n2_3" priority="1">
        <lane id="n2_2_to_n2_3_0" index="0" speed="13.89" length="88.80" shape="207.20,198.40 296.00,198.40"/>
    </edge>
    <edge id="n2_2_to_n3_2" from="n2_2" to="n3_2" priority="1">
        <lane id="n2_2_to_n3_2_0" index="0" speed="13.89" length="85.60" shape="201.60,207.20 201.60,292.80"/>
    </edge>
    <edge id="n2_3_to_n2_2" from="n2_3" to="n2_2" priority="1">
        <lane id="n2_3_to_n2_2_0" index="0" speed="13.89" length="88.80" shape="296.00,201.60 207.20,201.60"/>
    </edge>
    <edge id="n2_3_to_n2_4" from="n2_3" to="n2_4" priority="1">
        <lane id="n2_3_to_n2_4_0" index="0" speed="13.89" length="85.60" shape="307.20,198.40 392.80,198.40"/>
    </edge>
    <edge id="n2_3_to_n3_3" from="n2_3" to="n3_3" priority="1">
        <lane id="n2_3_to_n3_3_0" index="0" speed="13.89" length="85.60" shape="301.60,207.20 301.60,292.80"/>
    </edge>
    <edge id="n2_4_to_n1_4" from="n2_4" to="n1_4" priority="1">
        <lane id="n2_4_to_n1_4_0" index="0" speed="13.89" length="88.80" shape="398.40,192.80 398.40,104.00"/>
    </edge>
    <edge id="n2_4_to_n2_3" from="n2_4" to="n2_3" priority="1">
        <lane id="n2_4_to_n2_3_0" index="0" speed="13.89" length="85.60" shape="392.80,201.60 307.20,201.60"/>
    </edge>
    <edge id="n2_4_to_n2_5" from="n2_4" to="n2_5" priority="1">
        <lane id="n2_4_to_n2_5_0" index="0" speed="13.89" length="85.60" shape="407.20,198.40 492.80,198.40"/>
    </edge>
    <edge id="n2_4_to_n3_4" from="n2_4" to="n3_4" priority="1">
        <lane id="n2_4_to_n3_4_0" index="0" speed="13.89" length="85.60" shape="401.60,207.20 401.60,292.80"/>
    </edge>
    <edge id="n2_5_to_n1_5" from="n2_5" to="n1_5" priority="1">
        <lane id="n2_5_to_n1_5_0" index="0" speed="13.89" length="88.80" shape="498.40,192.80 498.40,104.00"/>
    </edge>
    <edge id="n2_5_to_n2_4" from="n2_5" to="n2_4" priority="1">
        <lane id="n2_5_to_n2_4_0" index="0" speed="13.89" length="85.60" shape="492.80,201.60 407.20,201.60"/>
    </edge>
    <edge id="n2_5_to_n2_6" from="n2_5" to="n2_6" priority="1">
        <lane id="n2_5_to_n2_6_0" index="0" speed="13.89" length="85.60" shape="507.20,198.40 592.80,198.40"/>
    </edge>
    <edge id="n2_5_to_n3_5" from="n2_5" to="n3_5" priority="1">
        <lane id="n2_5_to_n3_5_0" index="0" speed="13.89" length="85.60" shape="501.60,207.20 501.60,292.80"/>
    </edge>
    <edge id="n2_6_to_n1_6" from="n2_6" to="n1_6" priority="1">
        <lane id="n2_6_to_n1_6_0" index="0" speed="13.89" length="88.80" shape="598.40,192.80 598.40,104.00"/>
    </edge>
    <edge id="n2_6_to_n2_5" from="n2_6" to="n2_5" priority="1">
        <lane id="n2_6_to_n2_5_0" index="0" speed="13.89" length="85.60" shape="592.80,201.60 507.20,201.60"/>
    </edge>
    <edge id="n2_6_to_n3_6" from="n2_6" to="n3_6" priority="1">
        <lane id="n2_6_to_n3_6_0" index="0" speed="13.89" length="85.60" shape="601.60,207.20 601.60,292.80"/>
    </edge>
    <edge id="n3_0_to_n2_0" from="n3_0" to="n2_0" priority="1">
        <lane id="n3_0_to_n2_0_0" index="0" speed="13.89" length="85.60" shape="-1.60,292.80 -1.60,207.20"/>
    </edge>
    <edge id="n3_0_to_n3_1" from="n3_0" to="n3_1" priority="1">
        <lane id="n3_0_to_n3_1_0" index="0" speed="13.89" length="85.60" shape="7.20,298.40 92.80,298.40"/>
    </edge>
    <edge id="n3_0_to_n4_0" from="n3_0" to="n4_0" priority="1">
        <lane id="n3_0_to_n4_0_0" index="0" speed="13.89" length="88.80" shape="1.60,307.20 1.60,396.00"/>
    </edge>
    <edge id="n3_1_to_n2_1" from="n3_1" to="n2_1" priority="1">
        <lane id="n3_1_to_n2_1_0" index="0" speed="13.89" length="85.60" shape="98.40,292.80 98.40,207.20"/>
    </edge>
    <edge id="n3_1_to_n3_0" from="n3_1" to="n3_0" priority="1">
        <lane id="n3_1_to_n3_0_0" index="0" speed="13.89" length="85.60" shape="92.80,301.60 7.20,301.60"/>
    </edge>
    <edge id="n3_1_to_n3_2" from="n3_1" to="n3_2" priority="1">
        <lane id="n3_1_to_n3_2_0" index="0" speed="13.89" length="85.60" shape="107.20,298.40 192.80,298.40"/>
    </edge>
    <edge id="n3_1_to_n4_1" from="n3_1" to="n4_1" priority="1">
        <lane id="n3_1_to_n4_1_0" index="0" speed="13.89" length="88.80" shape="101.60,307.20 101.60,396.00"/>
    </edge>
    <edge id="n3_2_to_n2_2" from="n3_2" to="n2_2" priority="1">
        <lane id="n3_2_to_n2_2_0" index="0" speed="13.89" length="85.60" shape="198.40,292.80 198.40,207.20"/>
    </edge>
    <edge id="n3_2_to_n3_1" from="n3_2" to="n3_1" priority="1">
        <lane id="n3_2_to_n3_1_0" index="0" speed="13.89" length="85.60" shape="192.80,301.60 107.20,301.60"/>
    </edge>
    <edge id="n3_2_to_n3_3" from="n3_2" to="n3_3" priority="1">
        <lane id="n3_2_to_n3_3_0" index="0" speed="13.89" length="88.80" shape="207.20,298.40 296.00,298.40"/>
    </edge>
    <edge id="n3_2_to_n4_2" from="n3_2" to="n4_2" priority="1">
        <lane id="n3_2_to_n4_2_0" index="0" speed="13.89" length="88.80" shape="201.60,307.20 201.60,396.00"/>
    </edge>
    <edge id="n3_3_to_n3_2" from="n3_3" to="n3_2" priority="1">
        <lane id="n3_3_to_n3_2_0" index="0" speed="13.89" length="88.80" shape="296.00,301.60 207.20,301.60"/>
    </edge>
    <edge id="n3_3_to_n3_4" from="n3_3" to="n3_4" priority="1">
        <lane id="n3_3_to_n3_4_0" index="0" speed="13.89" length="85.60" shape="307.20,298.40 392.80,298.40"/>
    </edge>
    <edge id="n3_3_to_n4_3" from="n3_3" to="n4_3" priority="1">
        <lane id="n3_3_to_n4_3_0" index="0" speed="13.89" length="88.80" shape="301.60,307.20 301.60,396.00"/>
    </edge>
    <edge id="n3_4_to_n2_4" from="n3_4" to="n2_4" priority="1">
        <lane id="n3_4_to_n2_4_0" index="0" speed="13.89" length="85.60" shape="398.40,292.80 398.40,207.20"/>
    </edge>
    <edge id="n3_4_to_n3_3" from="n3_4" to="n3_3" priority="1">
        <lane id="n3_4_to_n3_3_0" index="0" speed="13.89" length="85.60" shape="392.80,301.60 307.20,301.60"/>
    </edge>
    <edge id="n3_4_to_n3_5" from="n3_4" to="n3_5" priority="1">
        <lane id="n3_4_to_n3_5_0" index="0" speed="13.89" length="85.60" shape="407.20,298.40 492.80,298.40"/>
    </edge>
    <edge id="n3_4_to_n4_4" from="n3_4" to="n4_4" priority="1">
        <lane id="n3_4_to_n4_4_0" index="0" speed="13.89" length="88.80" shape="401.60,307.20 401.60,396.00"/>
    </edge>
    <edge id="n3_5_to_n2_5" from="n3_5" to="n2_5" priority="1">
        <lane id="n3_5_to_n2_5_0" index="0" speed="13.89" length="85.60" shape="498.40,292.80 498.40,207.20"/>
    </edge>
    <edge id="n3_5_to_n3_4" from="n3_5" to="n3_4" priority="1">
        <lane id="n3_5_to_n3_4_0" index="0" speed="13.89" length="85.60" shape="492.80,301.60 407.20,301.60"/>
    </edge>
    <edge id="n3_5_to_n3_6" from="n3_5" to="n3_6" priority="1">
        <lane id="n3_5_to_n3_6_0" index="0" speed="13.89" length="85.60" shape="507.20,298.40 592.80,298.40"/>
    </edge>
    <edge id="n3_5_to_n4_5" from="n3_5" to="n4_5" priority="1">
        <lane id="n3_5_to_n4_5_0" index="0" speed="13.89" length="88.80" shape="501.60,307.20 501.60,396.00"/>
    </edge>
    <edge id="n3_6_to_n2_6" from="n3_6" to="n2_6" priority="1">
        <lane id="n3_6_to_n2_6_0" index="0" speed="13.89" length="85.60" shape="598.40,292.80 598.40,207.20"/>
    </edge>
    <edge id="n3_6_to_n3_5" from="n3_6" to="n3_5" priority="1">
        <lane id="n3_6_to_n3_5_0" index="0" speed="13.89" length="85.60" shape="592.80,301.60 507.20,301.60"/>
    </edge>
    <edge id="n3_6_to_n4_6" from="n3_6" to="n4_6" priority="1">
        <lane id="n3_6_to_n4_6_0" index="0" speed="13.89" length="88.80" shape="601.60,307.20 601.60,396.00"/>
    </edge>
    <edge id="n4_0_to_n3_0" from="n4_0" to="n3_0" priority="1">
        <lane id="n4_0_to_n3_0_0" index="0" speed="13.89" length="88.80" shape="-1.60,396.00 -1.60,307.20"/>
    </edge>
    <edge id="n4_0_to_n5_0" from="n4_0" to="n5_0" priority="1">
        <lane id="n4_0_to_n5_0_0" index="0" speed="13.89" length="89.60" shape="1.60,407.20 1.60,496.80"/>
    </edge>
    <edge id="n4_1_to_n3_1" from="n4_1" to="n3_1" priority="1">
        <lane id="n4_1_to_n3_1_0" index="0" speed="13.89" length="88.80" shape="98.40,396.00 98.40,307.20"/>
    </edge>
    <edge id="n4_1_to_n4_0" from="n4_1" to="n4_0" priority="1">
        <lane id="n4_1_to_n4_0_0" index="0" speed="13.89" length="85.60" shape="92.80,401.60 7.20,401.60"/>
    </edge>
    <edge id="n4_1_to_n5_1" from="n4_1" to="n5_1" priority="1">
        <lane id="n4_1_to_n5_1_0" index="0" speed="13.89" length="85.60" shape="101.60,407.20 101.60,492.80"/>
    </edge>
    <edge id="n4_2_to_n3_2" from="n4_2" to="n3_2" priority="1">
        <lane id="n4_2_to_n3_2_0" index="0" speed="13.89" length="88.80" shape="198.40,396.00 198.40,307.20"/>
    </edge>
    <edge id="n4_2_to_n4_1" from="n4_2" to="n4_1" priority="1">
        <lane id="n4_2_to_n4_1_0" index="0" speed="13.89" length="85.60" shape="192.80,401.60 107.20,401.60"/>
    </edge>
    <edge id="n4_2_to_n5_2" from="n4_2" to="n5_2" priority="1">
        <lane id="n4_2_to_n5_2_0" index="0" speed="13.89" length="85.60" shape="201.60,407.20 201.60,492.80"/>
    </edge>
    <edge id="n4_3_to_n4_2" from="n4_3" to="n4_2" priority="1">
        <lane id="n4_3_to_n4_2_0" index="0" speed="13.89" length="88.80" shape="296.00,401.60 207.20,401.60"/>
    </edge>
    <edge id="n4_3_to_n5_3" from="n4_3" to="n5_3" priority="1">
        <lane id="n4_3_to_n5_3_0" index="0" speed="13.89" length="85.60" shape="301.60,407.20 301.60,492.80"/>
    </edge>
    <edge id="n4_4_to_n3_4" from="n4_4" to="n3_4" priority="1">
        <lane id="n4_4_to_n3_4_0" index="0" speed="13.89" length="88.80" shape="398.40,396.00 398.40,307.20"/>
    </edge>
    <edge id="n4_4_to_n4_3" from="n4_4" to="n4_3" priority="1">
        <lane id="n4_4_to_n4_3_0" index="0" speed="13.89" length="85.60" shape="392.80,401.60 307.20,401.60"/>
    </edge>
    <edge id="n4_4_to_n5_4" from="n4_4" to="n5_4" priority="1">
        <lane id="n4_4_to_n5_4_0" index="0" speed="13.89" length="85.60" shape="401.60,407.20 401.60,492.80"/>
    </edge>
    <edge id="n4_5_to_n3_5" from="n4_5" to="n3_5" priority="1">
        <lane id="n4_5_to_n3_5_0" index="0" speed="13.89" length="88.80" shape="498.40,396.00 498.40,307.20"/>
    </edge>
    <edge id="n4_5_to_n4_4" from="n4_5" to="n4_4" priority="1">
        <lane id="n4_5_to_n4_4_0" index="0" speed="13.89" length="85.60" shape="492.80,401.60 407.20,401.60"/>
    </edge>
    <edge id="n4_5_to_n5_5" from="n4_5" to="n5_5" priority="1">
        <lane id="n4_5_to_n5_5_0" index="0" speed="13.89" length="85.60" shape="501.60,407.20 501.60,492.80"/>
    </edge>
    <edge id="n4_6_to_n3_6" from="n4_6" to="n3_6" priority="1">
        <lane id="n4_6_to_n3_6_0" index="0" speed="13.89" length="88.80" shape="598.40,396.00 598.40,307.20"/>
    </edge>
    <edge id="n4_6_to_n4_5" from="n4_6" to="n4_5" priority="1">
        <lane id="n4_6_to_n4_5_0" index="0" speed="13.89" length="85.60" shape="592.80,401.60 507.20,401.60"/>
    </edge>
    <edge id="n4_6_to_n5_6" from="n4_6" to="n5_6" priority="1">
        <lane id="n4_6_to_n5_6_0" index="0" speed="13.89" length="89.60" shape="601.60,407.20 601.60,496.80"/>
    </edge>
    <edge id="n5_0_to_n4_0" from="n5_0" to="n4_0" priority="1">
        <lane id="n5_0_to_n4_0_0" index="0" speed="13.89" length="89.60" shape="-1.60,496.80 -1.60,407.20"/>
    </edge>
    <edge id="n5_0_to_n5_1" from="n5_0" to="n5_1" priority="1">
        <lane id="n5_0_to_n5_1_0" index="0" speed="13.89" length="89.60" shape="3.20,498.40 92.80,498.40"/>
    </edge>
    <edge id="n5_1_to_n4_1" from="n5_1" to="n4_1" priority="1">
        <lane id="n5_1_to_n4_1_0" index="0" speed="13.89" length="85.60" shape="98.40,492.80 98.40,407.20"/>
    </edge>
    <edge id="n5_1_to_n5_0" from="n5_1" to="n5_0" priority="1">
        <lane id="n5_1_to_n5_0_0" index="0" speed="13.89" length="89.60" shape="92.80,501.60 3.20,501.60"/>
    </edge>
    <edge id="n5_1_to_n5_2" from="n5_1" to="n5_2" priority="1">
        <lane id="n5_1_to_n5_2_0" index="0" speed="13.89" length="85.60" shape="107.20,498.40 192.80,498.40"/>
    </edge>
    <edge id="n5_2_to_n4_2" from="n5_2" to="n4_2" priority="1">
        <lane id="n5_2_to_n4_2_0" index="0" speed="13.89" length="85.60" shape="198.40,492.80 198.40,407.20"/>
    </edge>
    <edge id="n5_2_to_n5_1" from="n5_2" to="n5_1" priority="1">
        <lane id="n5_2_to_n5_1_0" index="0" speed="13.89" length="85.60" shape="192.80,501.60 107.20,501.60"/>
    </edge>
    <edge id="n5_2_to_n5_3" from="n5_2" to="n5_3" priority="1">
        <lane id="n5_2_to_n5_3_0" index="0" speed="13.89" length="88.80" shape="207.20,498.40 296.00,498.40"/>
    </edge>
    <edge id="n5_3_to_n5_2" from="n5_3" to="n5_2" priority="1">
        <lane id="n5_3_to_n5_2_0" index="0" speed="13.89" length="88.80" shape="296.00,501.60 207.20,501.60"/>
    </edge>
    <edge id="n5_3_to_n5_4" from="n5_3" to="n5_4" priority="1">
        <lane id="n5_3_to_n5_4_0" index="0" speed="13.89" length="85.60" shape="307.20,498.40 392.80,498.40"/>
    </edge>
    <edge id="n5_4_to_n4_4" from="n5_4" to="n4_4" priority="1">
        <lane id="n5_4_to_n4_4_0" index="0" speed="13.89" length="85.60" shape="398.40,492.80 398.40,407.20"/>
    </edge>
    <edge id="n5_4_to_n5_3" from="n5_4" to="n5_3" priority="1">
        <lane id="n5_4_to_n5_3_0" index="0" speed="13.89" length="85.60" shape="392.80,501.60 307.20,501.60"/>
    </edge>
    <edge id="n5_4_to_n5_5" from="n5_4" to="n5_5" priority="1">
        <lane id="n5_4_to_n5_5_0" index="0" speed="13.89" length="85.60" shape="407.20,498.40 492.80,498.40"/>
    </edge>
    <edge id="n5_5_to_n4_5" from="n5_5" to="n4_5" priority="1">
        <lane id="n5_5_to_n4_5_0" index="0" speed="13.89" length="85.60" shape="498.40,492.80 498.40,407.20"/>
    </edge>
    <edge id="n5_5_to_n5_4" from="n5_5" to="n5_4" priority="1">
        <lane id="n5_5_to_n5_4_0" index="0" speed="13.89" length="85.60" shape="492.80,501.60 407.20,501.60"/>
    </edge>
    <edge id="n5_5_to_n5_6" from="n5_5" to="n5_6" priority="1">
        <lane id="n5_5_to_n5_6_0" index="0" speed="13.89" length="89.60" shape="507.20,498.40 596.80,498.40"/>
    </edge>
    <edge id="n5_6_to_n4_6" from="n5_6" to="n4_6" priority="1">
        <lane id="n5_6_to_n4_6_0" index="0" speed="13.89" length="89.60" shape="598.40,496.80 598.40,407.20"/>
    </edge>
    <edge id="n5_6_to_n5_5" from="n5_6" to="n5_5" priority="1">
        <lane id="n5_6_to_n5_5_0" index="0" speed="13.89" length="89.60" shape="596.80,501.60 507.20,501.60"/>
    </edge>

    <junction id="n0_0" type="priority" x="0.00" y="0.00" incLanes="n1_0_to_n0_0_0 n0_1_to_n0_0_0" intLanes=":n0_0_0_0 :n0_0_1_0" shape="-3.20,3.20 3.20,3.20 3.20,-3.20 -0.36,-2.49 -1.60,-1.60 -2.49,-0.36 -3.02,1.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n0_1" type="priority" x="100.00" y="0.00" incLanes="n1_1_to_n0_1_0 n0_2_to_n0_1_0 n0_0_to_n0_1_0" intLanes=":n0_1_0_0 :n0_1_1_0 :n0_1_2_0 :n0_1_3_0 :n0_1_4_0 :n0_1_9_0 :n0_1_6_0 :n0_1_10_0 :n0_1_11_0" shape="96.80,7.20 103.20,7.20 103.64,4.98 104.20,4.20 104.98,3.64 105.98,3.31 107.20,3.20 107.20,-3.20 92.80,-3.20 92.80,3.20 95.02,3.64 95.80,4.20 96.36,4.98 96.69,5.98">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n0_2" type="priority" x="200.00" y="0.00" incLanes="n1_2_to_n0_2_0 n0_3_to_n0_2_0 n0_1_to_n0_2_0" intLanes=":n0_2_0_0 :n0_2_1_0 :n0_2_2_0 :n0_2_3_0 :n0_2_4_0 :n0_2_9_0 :n0_2_6_0 :n0_2_10_0 :n0_2_11_0" shape="196.80,7.20 203.20,7.20 203.64,4.98 204.20,4.20 204.98,3.64 205.98,3.31 207.20,3.20 207.20,-3.20 192.80,-3.20 192.80,3.20 195.02,3.64 195.80,4.20 196.36,4.98 196.69,5.98">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n0_3" type="priority" x="300.00" y="0.00" incLanes="n0_4_to_n0_3_0 n0_2_to_n0_3_0" intLanes=":n0_3_0_0 :n0_3_1_0 :n0_3_6_0 :n0_3_3_0 :n0_3_7_0 :n0_3_8_0" shape="300.00,7.20 303.20,7.20 303.64,4.98 304.20,4.20 304.98,3.64 305.98,3.31 307.20,3.20 307.20,-3.20 296.00,-3.20 296.00,3.20 298.22,3.64 299.00,4.20 299.56,4.98 299.89,5.98">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="n0_4" type="priority" x="400.00" y="0.00" incLanes="n1_4_to_n0_4_0 n0_5_to_n0_4_0 n0_3_to_n0_4_0" intLanes=":n0_4_0_0 :n0_4_1_0 :n0_4_2_0 :n0_4_3_0 :n0_4_4_0 :n0_4_9_0 :n0_4_6_0 :n0_4_10_0 :n0_4_11_0" shape="396.80,7.20 403.20,7.20 403.64,4.98 404.20,4.20 404.98,3.64 405.98,3.31 407.20,3.20 407.20,-3.20 392.80,-3.20 392.80,3.20 395.02,3.64 395.80,4.20 396.36,4.98 396.69,5.98">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n0_5" type="priority" x="500.00" y="0.00" incLanes="n1_5_to_n0_5_0 n0_6_to_n0_5_0 n0_4_to_n0_5_0" intLanes=":n0_5_0_0 :n0_5_1_0 :n0_5_2_0 :n0_5_3_0 :n0_5_4_0 :n0_5_9_0 :n0_5_6_0 :n0_5_10_0 :n0_5_11_0" shape="496.80,7.20 503.20,7.20 503.64,4.98 504.20,4.20 504.98,3.64 505.98,3.31 507.20,3.20 507.20,-3.20 492.80,-3.20 492.80,3.20 495.02,3.64 495.80,4.20 496.36,4.98 496.69,5.98">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n0_6" type="priority" x="600.00" y="0.00" incLanes="n1_6_to_n0_6_0 n0_5_to_n0_6_0" intLanes=":n0_6_0_0 :n0_6_1_0" shape="596.80,3.20 603.20,3.20 602.49,-0.36 601.60,-1.60 600.36,-2.49 598.76,-3.02 596.80,-3.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n1_0" type="priority" x="0.00" y="100.00" incLanes="n2_0_to_n1_0_0 n0_0_to_n1_0_0" intLanes=":n1_0_0_0 :n1_0_6_0 :n1_0_7_0 :n1_0_3_0 :n1_0_4_0 :n1_0_8_0" shape="-3.20,104.00 3.20,104.00 3.64,101.78 4.20,101.00 4.98,100.44 5.98,100.11 7.20,100.00 7.20,96.80 4.98,96.36 4.20,95.80 3.64,95.02 3.31,94.02 3.20,92.80 -3.20,92.80">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="1"/>
        <request index="2" response="010000" foes="010000" cont="1"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000001" foes="000001" cont="1"/>
    </junction>
    <junction id="n1_1" type="priority" x="100.00" y="100.00" incLanes="n2_1_to_n1_1_0 n0_1_to_n1_1_0 n1_0_to_n1_1_0" intLanes=":n1_1_0_0 :n1_1_9_0 :n1_1_10_0 :n1_1_3_0 :n1_1_4_0 :n1_1_11_0 :n1_1_6_0 :n1_1_7_0 :n1_1_8_0" shape="96.80,104.00 103.20,104.00 103.64,101.78 104.20,101.00 104.98,100.44 105.98,100.11 107.20,100.00 107.20,96.80 104.98,96.36 104.20,95.80 103.64,95.02 103.31,94.02 103.20,92.80 96.80,92.80 96.36,95.02 95.80,95.80 95.02,96.36 94.02,96.69 92.80,96.80 92.80,100.00 95.02,100.44 95.80,101.00 96.36,101.78 96.69,102.78">
        <request index="0" response="000000000" foes="111100000" cont="0"/>
        <request index="1" response="000011000" foes="110011000" cont="1"/>
        <request index="2" response="100010000" foes="100010000" cont="1"/>
        <request index="3" response="000000000" foes="010000010" cont="0"/>
        <request index="4" response="000000000" foes="110000110" cont="0"/>
        <request index="5" response="001000001" foes="001000001" cont="1"/>
        <request index="6" response="000000001" foes="000100001" cont="0"/>
        <request index="7" response="000011011" foes="000011011" cont="0"/>
        <request index="8" response="000010011" foes="000010111" cont="0"/>
    </junction>
    <junction id="n1_2" type="priority" x="200.00" y="100.00" incLanes="n2_2_to_n1_2_0 n0_2_to_n1_2_0 n1_1_to_n1_2_0" intLanes=":n1_2_0_0 :n1_2_9_0 :n1_2_10_0 :n1_2_3_0 :n1_2_4_0 :n1_2_11_0 :n1_2_6_0 :n1_2_7_0 :n1_2_8_0" shape="196.80,104.00 203.20,104.00 203.64,101.78 204.20,101.00 204.98,100.44 205.98,100.11 207.20,100.00 207.20,96.80 204.98,96.36 204.20,95.80 203.64,95.02 203.31,94.02 203.20,92.80 196.80,92.80 196.36,95.02 195.80,95.80 195.02,96.36 194.02,96.69 192.80,96.80 192.80,100.00 195.02,100.44 195.80,101.00 196.36,101.78 196.69,102.78">
        <request index="0" response="000000000" foes="111100000" cont="0"/>
        <request index="1" response="000011000" foes="110011000" cont="1"/>
        <request index="2" response="100010000" foes="100010000" cont="1"/>
        <request index="3" response="000000000" foes="010000010" cont="0"/>
        <request index="4" response="000000000" foes="110000110" cont="0"/>
        <request index="5" response="001000001" foes="001000001" cont="1"/>
        <request index="6" response="000000001" foes="000100001" cont="0"/>
        <request index="7" response="000011011" foes="000011011" cont="0"/>
        <request index="8" response="000010011" foes="000010111" cont="0"/>
    </junction>
    <junction id="n1_3" type="priority" x="300.00" y="100.00" incLanes="n0_3_to_n1_3_0 n1_2_to_n1_3_0" intLanes=":n1_3_0_0 :n1_3_1_0 :n1_3_2_0 :n1_3_4_0" shape="300.00,104.00 303.20,104.00 303.64,101.78 304.20,101.00 304.98,100.44 305.98,100.11 307.20,100.00 307.20,96.80 304.98,96.36 304.20,95.80 303.64,95.02 303.31,94.02 303.20,92.80 300.00,92.80 299.56,95.02 299.00,95.80 298.22,96.36 297.22,96.69 296.00,96.80 296.00,100.00 298.22,100.44 299.00,101.00 299.56,101.78 299.89,102.78">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="n1_4" type="priority" x="400.00" y="100.00" incLanes="n2_4_to_n1_4_0 n0_4_to_n1_4_0 n1_3_to_n1_4_0" intLanes=":n1_4_0_0 :n1_4_9_0 :n1_4_10_0 :n1_4_3_0 :n1_4_4_0 :n1_4_11_0 :n1_4_6_0 :n1_4_7_0 :n1_4_8_0" shape="396.80,104.00 403.20,104.00 403.64,101.78 404.20,101.00 404.98,100.44 405.98,100.11 407.20,100.00 407.20,96.80 404.98,96.36 404.20,95.80 403.64,95.02 403.31,94.02 403.20,92.80 396.80,92.80 396.36,95.02 395.80,95.80 395.02,96.36 394.02,96.69 392.80,96.80 392.80,100.00 395.02,100.44 395.80,101.00 396.36,101.78 396.69,102.78">
        <request index="0" response="000000000" foes="111100000" cont="0"/>
        <request index="1" response="000011000" foes="110011000" cont="1"/>
        <request index="2" response="100010000" foes="100010000" cont="1"/>
        <request index="3" response="000000000" foes="010000010" cont="0"/>
        <request index="4" response="000000000" foes="110000110" cont="0"/>
        <request index="5" response="001000001" foes="001000001" cont="1"/>
        <request index="6" response="000000001" foes="000100001" cont="0"/>
        <request index="7" response="000011011" foes="000011011" cont="0"/>
        <request index="8" response="000010011" foes="000010111" cont="0"/>
    </junction>
    <junction id="n1_5" type="priority" x="500.00" y="100.00" incLanes="n2_5_to_n1_5_0 n0_5_to_n1_5_0 n1_4_to_n1_5_0" intLanes=":n1_5_0_0 :n1_5_9_0 :n1_5_10_0 :n1_5_3_0 :n1_5_4_0 :n1_5_11_0 :n1_5_6_0 :n1_5_7_0 :n1_5_8_0" shape="496.80,104.00 503.20,104.00 503.64,101.78 504.20,101.00 504.98,100.44 505.98,100.11 507.20,100.00 507.20,96.80 504.98,96.36 504.20,95.80 503.64,95.02 503.31,94.02 503.20,92.80 496.80,92.80 496.36,95.02 495.80,95.80 495.02,96.36 494.02,96.69 492.80,96.80 492.80,100.00 495.02,100.44 495.80,101.00 496.36,101.78 496.69,102.78">
        <request index="0" response="000000000" foes="111100000" cont="0"/>
        <request index="1" response="000011000" foes="110011000" cont="1"/>
        <request index="2" response="100010000" foes="100010000" cont="1"/>
        <request index="3" response="000000000" foes="010000010" cont="0"/>
        <request index="4" response="000000000" foes="110000110" cont="0"/>
        <request index="5" response="001000001" foes="001000001" cont="1"/>
        <request index="6" response="000000001" foes="000100001" cont="0"/>
        <request index="7" response="000011011" foes="000011011" cont="0"/>
        <request index="8" response="000010011" foes="000010111" cont="0"/>
    </junction>
    <junction id="n1_6" type="priority" x="600.00" y="100.00" incLanes="n2_6_to_n1_6_0 n0_6_to_n1_6_0 n1_5_to_n1_6_0" intLanes=":n1_6_0_0 :n1_6_6_0 :n1_6_2_0 :n1_6_7_0 :n1_6_4_0 :n1_6_5_0" shape="596.80,104.00 603.20,104.00 603.20,92.80 596.80,92.80 596.36,95.02 595.80,95.80 595.02,96.36 594.02,96.69 592.80,96.80 592.80,100.00 595.02,100.44 595.80,101.00 596.36,101.78 596.69,102.78">
        <request index="0" response="000000" foes="111000" cont="0"/>
        <request index="1" response="100100" foes="100100" cont="1"/>
        <request index="2" response="000000" foes="100010" cont="0"/>
        <request index="3" response="010001" foes="010001" cont="1"/>
        <request index="4" response="000001" foes="001001" cont="0"/>
        <request index="5" response="000101" foes="000111" cont="0"/>
    </junction>
    <junction id="n2_0" type="priority" x="0.00" y="200.00" incLanes="n3_0_to_n2_0_0 n2_1_to_n2_0_0 n1_0_to_n2_0_0" intLanes=":n2_0_0_0 :n2_0_9_0 :n2_0_10_0 :n2_0_3_0 :n2_0_4_0 :n2_0_5_0 :n2_0_6_0 :n2_0_7_0 :n2_0_11_0" shape="-3.20,207.20 3.20,207.20 3.64,204.98 4.20,204.20 4.98,203.64 5.98,203.31 7.20,203.20 7.20,196.80 4.98,196.36 4.20,195.80 3.64,195.02 3.31,194.02 3.20,192.80 -3.20,192.80">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n2_1" type="priority" x="100.00" y="200.00" incLanes="n3_1_to_n2_1_0 n2_2_to_n2_1_0 n1_1_to_n2_1_0 n2_0_to_n2_1_0" intLanes=":n2_1_0_0 :n2_1_1_0 :n2_1_16_0 :n2_1_17_0 :n2_1_4_0 :n2_1_5_0 :n2_1_6_0 :n2_1_7_0 :n2_1_8_0 :n2_1_9_0 :n2_1_18_0 :n2_1_19_0 :n2_1_12_0 :n2_1_13_0 :n2_1_14_0 :n2_1_15_0" shape="96.80,207.20 103.20,207.20 103.64,204.98 104.20,204.20 104.98,203.64 105.98,203.31 107.20,203.20 107.20,196.80 104.98,196.36 104.20,195.80 103.64,195.02 103.31,194.02 103.20,192.80 96.80,192.80 96.36,195.02 95.80,195.80 95.02,196.36 94.02,196.69 92.80,196.80 92.80,203.20 95.02,203.64 95.80,204.20 96.36,204.98 96.69,205.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n2_2" type="priority" x="200.00" y="200.00" incLanes="n3_2_to_n2_2_0 n2_3_to_n2_2_0 n1_2_to_n2_2_0 n2_1_to_n2_2_0" intLanes=":n2_2_0_0 :n2_2_1_0 :n2_2_16_0 :n2_2_17_0 :n2_2_4_0 :n2_2_5_0 :n2_2_6_0 :n2_2_7_0 :n2_2_8_0 :n2_2_9_0 :n2_2_18_0 :n2_2_19_0 :n2_2_12_0 :n2_2_13_0 :n2_2_14_0 :n2_2_15_0" shape="196.80,207.20 203.20,207.20 203.64,204.98 204.20,204.20 204.98,203.64 205.98,203.31 207.20,203.20 207.20,196.80 204.98,196.36 204.20,195.80 203.64,195.02 203.31,194.02 203.20,192.80 196.80,192.80 196.36,195.02 195.80,195.80 195.02,196.36 194.02,196.69 192.80,196.80 192.80,203.20 195.02,203.64 195.80,204.20 196.36,204.98 196.69,205.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n2_3" type="priority" x="300.00" y="200.00" incLanes="n2_4_to_n2_3_0 n1_3_to_n2_3_0 n2_2_to_n2_3_0" intLanes=":n2_3_0_0 :n2_3_1_0 :n2_3_9_0 :n2_3_3_0 :n2_3_4_0 :n2_3_5_0 :n2_3_6_0 :n2_3_10_0 :n2_3_11_0" shape="300.00,207.20 303.20,207.20 303.64,204.98 304.20,204.20 304.98,203.64 305.98,203.31 307.20,203.20 307.20,196.80 304.98,196.36 304.20,195.80 303.64,195.02 303.31,194.02 303.20,192.80 300.00,192.80 299.56,195.02 299.00,195.80 298.22,196.36 297.22,196.69 296.00,196.80 296.00,203.20 298.22,203.64 299.00,204.20 299.56,204.98 299.89,205.98">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="n2_4" type="priority" x="400.00" y="200.00" incLanes="n3_4_to_n2_4_0 n2_5_to_n2_4_0 n1_4_to_n2_4_0 n2_3_to_n2_4_0" intLanes=":n2_4_0_0 :n2_4_1_0 :n2_4_16_0 :n2_4_17_0 :n2_4_4_0 :n2_4_5_0 :n2_4_6_0 :n2_4_7_0 :n2_4_8_0 :n2_4_9_0 :n2_4_18_0 :n2_4_19_0 :n2_4_12_0 :n2_4_13_0 :n2_4_14_0 :n2_4_15_0" shape="396.80,207.20 403.20,207.20 403.64,204.98 404.20,204.20 404.98,203.64 405.98,203.31 407.20,203.20 407.20,196.80 404.98,196.36 404.20,195.80 403.64,195.02 403.31,194.02 403.20,192.80 396.80,192.80 396.36,195.02 395.80,195.80 395.02,196.36 394.02,196.69 392.80,196.80 392.80,203.20 395.02,203.64 395.80,204.20 396.36,204.98 396.69,205.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n2_5" type="priority" x="500.00" y="200.00" incLanes="n3_5_to_n2_5_0 n2_6_to_n2_5_0 n1_5_to_n2_5_0 n2_4_to_n2_5_0" intLanes=":n2_5_0_0 :n2_5_1_0 :n2_5_16_0 :n2_5_17_0 :n2_5_4_0 :n2_5_5_0 :n2_5_6_0 :n2_5_7_0 :n2_5_8_0 :n2_5_9_0 :n2_5_18_0 :n2_5_19_0 :n2_5_12_0 :n2_5_13_0 :n2_5_14_0 :n2_5_15_0" shape="496.80,207.20 503.20,207.20 503.64,204.98 504.20,204.20 504.98,203.64 505.98,203.31 507.20,203.20 507.20,196.80 504.98,196.36 504.20,195.80 503.64,195.02 503.31,194.02 503.20,192.80 496.80,192.80 496.36,195.02 495.80,195.80 495.02,196.36 494.02,196.69 492.80,196.80 492.80,203.20 495.02,203.64 495.80,204.20 496.36,204.98 496.69,205.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n2_6" type="priority" x="600.00" y="200.00" incLanes="n3_6_to_n2_6_0 n1_6_to_n2_6_0 n2_5_to_n2_6_0" intLanes=":n2_6_0_0 :n2_6_1_0 :n2_6_9_0 :n2_6_3_0 :n2_6_10_0 :n2_6_11_0 :n2_6_6_0 :n2_6_7_0 :n2_6_8_0" shape="596.80,207.20 603.20,207.20 603.20,192.80 596.80,192.80 596.36,195.02 595.80,195.80 595.02,196.36 594.02,196.69 592.80,196.80 592.80,203.20 595.02,203.64 595.80,204.20 596.36,204.98 596.69,205.98">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="n3_0" type="priority" x="0.00" y="300.00" incLanes="n4_0_to_n3_0_0 n3_1_to_n3_0_0 n2_0_to_n3_0_0" intLanes=":n3_0_0_0 :n3_0_9_0 :n3_0_10_0 :n3_0_3_0 :n3_0_4_0 :n3_0_5_0 :n3_0_6_0 :n3_0_7_0 :n3_0_11_0" shape="-3.20,307.20 3.20,307.20 3.64,304.98 4.20,304.20 4.98,303.64 5.98,303.31 7.20,303.20 7.20,296.80 4.98,296.36 4.20,295.80 3.64,295.02 3.31,294.02 3.20,292.80 -3.20,292.80">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n3_1" type="priority" x="100.00" y="300.00" incLanes="n4_1_to_n3_1_0 n3_2_to_n3_1_0 n2_1_to_n3_1_0 n3_0_to_n3_1_0" intLanes=":n3_1_0_0 :n3_1_1_0 :n3_1_16_0 :n3_1_17_0 :n3_1_4_0 :n3_1_5_0 :n3_1_6_0 :n3_1_7_0 :n3_1_8_0 :n3_1_9_0 :n3_1_18_0 :n3_1_19_0 :n3_1_12_0 :n3_1_13_0 :n3_1_14_0 :n3_1_15_0" shape="96.80,307.20 103.20,307.20 103.64,304.98 104.20,304.20 104.98,303.64 105.98,303.31 107.20,303.20 107.20,296.80 104.98,296.36 104.20,295.80 103.64,295.02 103.31,294.02 103.20,292.80 96.80,292.80 96.36,295.02 95.80,295.80 95.02,296.36 94.02,296.69 92.80,296.80 92.80,303.20 95.02,303.64 95.80,304.20 96.36,304.98 96.69,305.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n3_2" type="priority" x="200.00" y="300.00" incLanes="n4_2_to_n3_2_0 n3_3_to_n3_2_0 n2_2_to_n3_2_0 n3_1_to_n3_2_0" intLanes=":n3_2_0_0 :n3_2_1_0 :n3_2_16_0 :n3_2_17_0 :n3_2_4_0 :n3_2_5_0 :n3_2_6_0 :n3_2_7_0 :n3_2_8_0 :n3_2_9_0 :n3_2_18_0 :n3_2_19_0 :n3_2_12_0 :n3_2_13_0 :n3_2_14_0 :n3_2_15_0" shape="196.80,307.20 203.20,307.20 203.64,304.98 204.20,304.20 204.98,303.64 205.98,303.31 207.20,303.20 207.20,296.80 204.98,296.36 204.20,295.80 203.64,295.02 203.31,294.02 203.20,292.80 196.80,292.80 196.36,295.02 195.80,295.80 195.02,296.36 194.02,296.69 192.80,296.80 192.80,303.20 195.02,303.64 195.80,304.20 196.36,304.98 196.69,305.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n3_3" type="priority" x="300.00" y="300.00" incLanes="n3_4_to_n3_3_0 n2_3_to_n3_3_0 n3_2_to_n3_3_0" intLanes=":n3_3_0_0 :n3_3_1_0 :n3_3_9_0 :n3_3_3_0 :n3_3_4_0 :n3_3_5_0 :n3_3_6_0 :n3_3_10_0 :n3_3_11_0" shape="300.00,307.20 303.20,307.20 303.64,304.98 304.20,304.20 304.98,303.64 305.98,303.31 307.20,303.20 307.20,296.80 304.98,296.36 304.20,295.80 303.64,295.02 303.31,294.02 303.20,292.80 300.00,292.80 299.56,295.02 299.00,295.80 298.22,296.36 297.22,296.69 296.00,296.80 296.00,303.20 298.22,303.64 299.00,304.20 299.56,304.98 299.89,305.98">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="n3_4" type="priority" x="400.00" y="300.00" incLanes="n4_4_to_n3_4_0 n3_5_to_n3_4_0 n2_4_to_n3_4_0 n3_3_to_n3_4_0" intLanes=":n3_4_0_0 :n3_4_1_0 :n3_4_16_0 :n3_4_17_0 :n3_4_4_0 :n3_4_5_0 :n3_4_6_0 :n3_4_7_0 :n3_4_8_0 :n3_4_9_0 :n3_4_18_0 :n3_4_19_0 :n3_4_12_0 :n3_4_13_0 :n3_4_14_0 :n3_4_15_0" shape="396.80,307.20 403.20,307.20 403.64,304.98 404.20,304.20 404.98,303.64 405.98,303.31 407.20,303.20 407.20,296.80 404.98,296.36 404.20,295.80 403.64,295.02 403.31,294.02 403.20,292.80 396.80,292.80 396.36,295.02 395.80,295.80 395.02,296.36 394.02,296.69 392.80,296.80 392.80,303.20 395.02,303.64 395.80,304.20 396.36,304.98 396.69,305.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n3_5" type="priority" x="500.00" y="300.00" incLanes="n4_5_to_n3_5_0 n3_6_to_n3_5_0 n2_5_to_n3_5_0 n3_4_to_n3_5_0" intLanes=":n3_5_0_0 :n3_5_1_0 :n3_5_16_0 :n3_5_17_0 :n3_5_4_0 :n3_5_5_0 :n3_5_6_0 :n3_5_7_0 :n3_5_8_0 :n3_5_9_0 :n3_5_18_0 :n3_5_19_0 :n3_5_12_0 :n3_5_13_0 :n3_5_14_0 :n3_5_15_0" shape="496.80,307.20 503.20,307.20 503.64,304.98 504.20,304.20 504.98,303.64 505.98,303.31 507.20,303.20 507.20,296.80 504.98,296.36 504.20,295.80 503.64,295.02 503.31,294.02 503.20,292.80 496.80,292.80 496.36,295.02 495.80,295.80 495.02,296.36 494.02,296.69 492.80,296.80 492.80,303.20 495.02,303.64 495.80,304.20 496.36,304.98 496.69,305.98">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000001100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000111" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="n3_6" type="priority" x="600.00" y="300.00" incLanes="n4_6_to_n3_6_0 n2_6_to_n3_6_0 n3_5_to_n3_6_0" intLanes=":n3_6_0_0 :n3_6_1_0 :n3_6_9_0 :n3_6_3_0 :n3_6_10_0 :n3_6_11_0 :n3_6_6_0 :n3_6_7_0 :n3_6_8_0" shape="596.80,307.20 603.20,307.20 603.20,292.80 596.80,292.80 596.36,295.02 595.80,295.80 595.02,296.36 594.02,296.69 592.80,296.80 592.80,303.20 595.02,303.64 595.80,304.20 596.36,304.98 596.69,305.98">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="n4_0" type="priority" x="0.00" y="400.00" incLanes="n5_0_to_n4_0_0 n4_1_to_n4_0_0 n3_0_to_n4_0_0" intLanes=":n4_0_0_0 :n4_0_6_0 :n4_0_2_0 :n4_0_3_0 :n4_0_4_0 :n4_0_7_0" shape="-3.20,407.20 3.20,407.20 3.64,404.98 4.20,404.20 4.98,403.64 5.98,403.31 7.20,403.20 7.20,400.00 4.98,399.56 4.20,399.00 3.64,398.22 3.31,397.22 3.20,396.00 -3.20,396.00">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="1"/>
        <request index="2" response="010000" foes="010010" cont="0"/>
        <request index="3" response="010001" foes="110001" cont="0"/>
        <request index="4" response="000000" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="1"/>
    </junction>
    <junction id="n4_1" type="priority" x="100.00" y="400.00" incLanes="n5_1_to_n4_1_0 n4_2_to_n4_1_0 n3_1_to_n4_1_0" intLanes=":n4_1_0_0 :n4_1_1_0 :n4_1_9_0 :n4_1_3_0 :n4_1_4_0 :n4_1_5_0 :n4_1_6_0 :n4_1_10_0 :n4_1_11_0" shape="96.80,407.20 103.20,407.20 103.64,404.98 104.20,404.20 104.98,403.64 105.98,403.31 107.20,403.20 107.20,400.00 104.98,399.56 104.20,399.00 103.64,398.22 103.31,397.22 103.20,396.00 96.80,396.00 96.36,398.22 95.80,399.00 95.02,399.56 94.02,399.89 92.80,400.00 92.80,403.20 95.02,403.64 95.80,404.20 96.36,404.98 96.69,405.98">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="n4_2" type="priority" x="200.00" y="400.00" incLanes="n5_2_to_n4_2_0 n4_3_to_n4_2_0 n3_2_to_n4_2_0" intLanes=":n4_2_0_0 :n4_2_1_0 :n4_2_9_0 :n4_2_3_0 :n4_2_4_0 :n4_2_5_0 :n4_2_6_0 :n4_2_10_0 :n4_2_11_0" shape="196.80,407.20 203.20,407.20 203.64,404.98 204.20,404.20 204.98,403.64 205.98,403.31 207.20,403.20 207.20,400.00 204.98,399.56 204.20,399.00 203.64,398.22 203.31,397.22 203.20,396.00 196.80,396.00 196.36,398.22 195.80,399.00 195.02,399.56 194.02,399.89 192.80,400.00 192.80,403.20 195.02,403.64 195.80,404.20 196.36,404.98 196.69,405.98">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="n4_3" type="priority" x="300.00" y="400.00" incLanes="n4_4_to_n4_3_0 n3_3_to_n4_3_0" intLanes=":n4_3_0_0 :n4_3_1_0 :n4_3_2_0 :n4_3_4_0" shape="300.00,407.20 303.20,407.20 303.64,404.98 304.20,404.20 304.98,403.64 305.98,403.31 307.20,403.20 307.20,400.00 304.98,399.56 304.20,399.00 303.64,398.22 303.31,397.22 303.20,396.00 300.00,396.00 299.56,398.22 299.00,399.00 298.22,399.56 297.22,399.89 296.00,400.00 296.00,403.20 298.22,403.64 299.00,404.20 299.56,404.98 299.89,405.98">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="1"/>
    </junction>
    <junction id="n4_4" type="priority" x="400.00" y="400.00" incLanes="n5_4_to_n4_4_0 n4_5_to_n4_4_0 n3_4_to_n4_4_0" intLanes=":n4_4_0_0 :n4_4_1_0 :n4_4_9_0 :n4_4_3_0 :n4_4_4_0 :n4_4_5_0 :n4_4_6_0 :n4_4_10_0 :n4_4_11_0" shape="396.80,407.20 403.20,407.20 403.64,404.98 404.20,404.20 404.98,403.64 405.98,403.31 407.20,403.20 407.20,400.00 404.98,399.56 404.20,399.00 403.64,398.22 403.31,397.22 403.20,396.00 396.80,396.00 396.36,398.22 395.80,399.00 395.02,399.56 394.02,399.89 392.80,400.00 392.80,403.20 395.02,403.64 395.80,404.20 396.36,404.98 396.69,405.98">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="n4_5" type="priority" x="500.00" y="400.00" incLanes="n5_5_to_n4_5_0 n4_6_to_n4_5_0 n3_5_to_n4_5_0" intLanes=":n4_5_0_0 :n4_5_1_0 :n4_5_9_0 :n4_5_3_0 :n4_5_4_0 :n4_5_5_0 :n4_5_6_0 :n4_5_10_0 :n4_5_11_0" shape="496.80,407.20 503.20,407.20 503.64,404.98 504.20,404.20 504.98,403.64 505.98,403.31 507.20,403.20 507.20,400.00 504.98,399.56 504.20,399.00 503.64,398.22 503.31,397.22 503.20,396.00 496.80,396.00 496.36,398.22 495.80,399.00 495.02,399.56 494.02,399.89 492.80,400.00 492.80,403.20 495.02,403.64 495.80,404.20 496.36,404.98 496.69,405.98">
        <request index="0" response="000000000" foes="010010000" cont="0"/>
        <request index="1" response="000000000" foes="110110000" cont="0"/>
        <request index="2" response="001001000" foes="001001000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000011" foes="011000011" cont="0"/>
        <request index="5" response="011000010" foes="111000010" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000011" foes="000110011" cont="1"/>
        <request index="8" response="000100010" foes="000100010" cont="1"/>
    </junction>
    <junction id="n4_6" type="priority" x="600.00" y="400.00" incLanes="n5_6_to_n4_6_0 n3_6_to_n4_6_0" intLanes=":n4_6_0_0 :n4_6_1_0 :n4_6_6_0 :n4_6_3_0 :n4_6_7_0 :n4_6_8_0" shape="596.80,407.20 603.20,407.20 603.20,396.00 596.80,396.00 596.36,398.22 595.80,399.00 595.02,399.56 594.02,399.89 592.80,400.00 592.80,403.20 595.02,403.64 595.80,404.20 596.36,404.98 596.69,405.98">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="n5_0" type="priority" x="0.00" y="500.00" incLanes="n5_1_to_n5_0_0 n4_0_to_n5_0_0" intLanes=":n5_0_0_0 :n5_0_1_0" shape="3.20,503.20 3.20,496.80 -3.20,496.80 -2.49,500.36 -1.60,501.60 -0.36,502.49 1.24,503.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n5_1" type="priority" x="100.00" y="500.00" incLanes="n5_2_to_n5_1_0 n4_1_to_n5_1_0 n5_0_to_n5_1_0" intLanes=":n5_1_0_0 :n5_1_9_0 :n5_1_10_0 :n5_1_3_0 :n5_1_4_0 :n5_1_5_0 :n5_1_6_0 :n5_1_7_0 :n5_1_11_0" shape="107.20,503.20 107.20,496.80 104.98,496.36 104.20,495.80 103.64,495.02 103.31,494.02 103.20,492.80 96.80,492.80 96.36,495.02 95.80,495.80 95.02,496.36 94.02,496.69 92.80,496.80 92.80,503.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n5_2" type="priority" x="200.00" y="500.00" incLanes="n5_3_to_n5_2_0 n4_2_to_n5_2_0 n5_1_to_n5_2_0" intLanes=":n5_2_0_0 :n5_2_9_0 :n5_2_10_0 :n5_2_3_0 :n5_2_4_0 :n5_2_5_0 :n5_2_6_0 :n5_2_7_0 :n5_2_11_0" shape="207.20,503.20 207.20,496.80 204.98,496.36 204.20,495.80 203.64,495.02 203.31,494.02 203.20,492.80 196.80,492.80 196.36,495.02 195.80,495.80 195.02,496.36 194.02,496.69 192.80,496.80 192.80,503.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n5_3" type="priority" x="300.00" y="500.00" incLanes="n5_4_to_n5_3_0 n4_3_to_n5_3_0 n5_2_to_n5_3_0" intLanes=":n5_3_0_0 :n5_3_6_0 :n5_3_2_0 :n5_3_3_0 :n5_3_4_0 :n5_3_7_0" shape="307.20,503.20 307.20,496.80 304.98,496.36 304.20,495.80 303.64,495.02 303.31,494.02 303.20,492.80 300.00,492.80 299.56,495.02 299.00,495.80 298.22,496.36 297.22,496.69 296.00,496.80 296.00,503.20">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="1"/>
        <request index="2" response="010000" foes="010010" cont="0"/>
        <request index="3" response="010001" foes="110001" cont="0"/>
        <request index="4" response="000000" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="1"/>
    </junction>
    <junction id="n5_4" type="priority" x="400.00" y="500.00" incLanes="n5_5_to_n5_4_0 n4_4_to_n5_4_0 n5_3_to_n5_4_0" intLanes=":n5_4_0_0 :n5_4_9_0 :n5_4_10_0 :n5_4_3_0 :n5_4_4_0 :n5_4_5_0 :n5_4_6_0 :n5_4_7_0 :n5_4_11_0" shape="407.20,503.20 407.20,496.80 404.98,496.36 404.20,495.80 403.64,495.02 403.31,494.02 403.20,492.80 396.80,492.80 396.36,495.02 395.80,495.80 395.02,496.36 394.02,496.69 392.80,496.80 392.80,503.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n5_5" type="priority" x="500.00" y="500.00" incLanes="n5_6_to_n5_5_0 n4_5_to_n5_5_0 n5_4_to_n5_5_0" intLanes=":n5_5_0_0 :n5_5_9_0 :n5_5_10_0 :n5_5_3_0 :n5_5_4_0 :n5_5_5_0 :n5_5_6_0 :n5_5_7_0 :n5_5_11_0" shape="507.20,503.20 507.20,496.80 504.98,496.36 504.20,495.80 503.64,495.02 503.31,494.02 503.20,492.80 496.80,492.80 496.36,495.02 495.80,495.80 495.02,496.36 494.02,496.69 492.80,496.80 492.80,503.20">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="n5_6" type="priority" x="600.00" y="500.00" incLanes="n4_6_to_n5_6_0 n5_5_to_n5_6_0" intLanes=":n5_6_0_0 :n5_6_1_0" shape="603.20,496.80 596.80,496.80 596.80,503.20 600.36,502.49 601.60,501.60 602.49,500.36 603.02,498.76">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":n0_1_9_0" type="internal" x="106.00" y="0.80" incLanes=":n0_1_5_0 n0_0_to_n0_1_0 n1_1_to_n0_1_0" intLanes=":n0_1_1_0 :n0_1_6_0"/>
    <junction id=":n0_1_10_0" type="internal" x="96.80" y="-0.96" incLanes=":n0_1_7_0 n0_2_to_n0_1_0" intLanes=":n0_1_1_0 :n0_1_2_0 :n0_1_3_0 :n0_1_4_0"/>
    <junction id=":n0_1_11_0" type="internal" x="94.00" y="-0.80" incLanes=":n0_1_8_0 n0_2_to_n0_1_0 n1_1_to_n0_1_0" intLanes=":n0_1_0_0 :n0_1_4_0"/>
    <junction id=":n0_2_9_0" type="internal" x="206.00" y="0.80" incLanes=":n0_2_5_0 n0_1_to_n0_2_0 n1_2_to_n0_2_0" intLanes=":n0_2_1_0 :n0_2_6_0"/>
    <junction id=":n0_2_10_0" type="internal" x="196.80" y="-0.96" incLanes=":n0_2_7_0 n0_3_to_n0_2_0" intLanes=":n0_2_1_0 :n0_2_2_0 :n0_2_3_0 :n0_2_4_0"/>
    <junction id=":n0_2_11_0" type="internal" x="194.00" y="-0.80" incLanes=":n0_2_8_0 n0_3_to_n0_2_0 n1_2_to_n0_2_0" intLanes=":n0_2_0_0 :n0_2_4_0"/>
    <junction id=":n0_3_6_0" type="internal" x="306.00" y="0.80" incLanes=":n0_3_2_0 n0_2_to_n0_3_0" intLanes=":n0_3_3_0"/>
    <junction id=":n0_3_7_0" type="internal" x="298.45" y="-1.05" incLanes=":n0_3_4_0 n0_4_to_n0_3_0" intLanes=":n0_3_0_0 :n0_3_1_0"/>
    <junction id=":n0_3_8_0" type="internal" x="297.20" y="-0.80" incLanes=":n0_3_5_0 n0_4_to_n0_3_0" intLanes=":n0_3_1_0"/>
    <junction id=":n0_4_9_0" type="internal" x="406.00" y="0.80" incLanes=":n0_4_5_0 n0_3_to_n0_4_0 n1_4_to_n0_4_0" intLanes=":n0_4_1_0 :n0_4_6_0"/>
    <junction id=":n0_4_10_0" type="internal" x="396.80" y="-0.96" incLanes=":n0_4_7_0 n0_5_to_n0_4_0" intLanes=":n0_4_1_0 :n0_4_2_0 :n0_4_3_0 :n0_4_4_0"/>
    <junction id=":n0_4_11_0" type="internal" x="394.00" y="-0.80" incLanes=":n0_4_8_0 n0_5_to_n0_4_0 n1_4_to_n0_4_0" intLanes=":n0_4_0_0 :n0_4_4_0"/>
    <junction id=":n0_5_9_0" type="internal" x="506.00" y="0.80" incLanes=":n0_5_5_0 n0_4_to_n0_5_0 n1_5_to_n0_5_0" intLanes=":n0_5_1_0 :n0_5_6_0"/>
    <junction id=":n0_5_10_0" type="internal" x="496.80" y="-0.96" incLanes=":n0_5_7_0 n0_6_to_n0_5_0" intLanes=":n0_5_1_0 :n0_5_2_0 :n0_5_3_0 :n0_5_4_0"/>
    <junction id=":n0_5_11_0" type="internal" x="494.00" y="-0.80" incLanes=":n0_5_8_0 n0_6_to_n0_5_0 n1_5_to_n0_5_0" intLanes=":n0_5_0_0 :n0_5_4_0"/>
    <junction id=":n1_0_6_0" type="internal" x="-1.05" y="101.55" incLanes=":n1_0_1_0 n0_0_to_n1_0_0" intLanes=":n1_0_3_0 :n1_0_4_0"/>
    <junction id=":n1_0_7_0" type="internal" x="-0.80" y="102.80" incLanes=":n1_0_2_0 n0_0_to_n1_0_0" intLanes=":n1_0_4_0"/>
    <junction id=":n1_0_8_0" type="internal" x="0.80" y="94.00" incLanes=":n1_0_5_0 n2_0_to_n1_0_0" intLanes=":n1_0_0_0"/>
    <junction id=":n1_1_9_0" type="internal" x="98.95" y="101.55" incLanes=":n1_1_1_0 n0_1_to_n1_1_0" intLanes=":n1_1_3_0 :n1_1_4_0 :n1_1_7_0 :n1_1_8_0"/>
    <junction id=":n1_1_10_0" type="internal" x="99.20" y="102.80" incLanes=":n1_1_2_0 n0_1_to_n1_1_0 n1_0_to_n1_1_0" intLanes=":n1_1_4_0 :n1_1_8_0"/>
    <junction id=":n1_1_11_0" type="internal" x="100.80" y="94.00" incLanes=":n1_1_5_0 n1_0_to_n1_1_0 n2_1_to_n1_1_0" intLanes=":n1_1_0_0 :n1_1_6_0"/>
    <junction id=":n1_2_9_0" type="internal" x="198.95" y="101.55" incLanes=":n1_2_1_0 n0_2_to_n1_2_0" intLanes=":n1_2_3_0 :n1_2_4_0 :n1_2_7_0 :n1_2_8_0"/>
    <junction id=":n1_2_10_0" type="internal" x="199.20" y="102.80" incLanes=":n1_2_2_0 n0_2_to_n1_2_0 n1_1_to_n1_2_0" intLanes=":n1_2_4_0 :n1_2_8_0"/>
    <junction id=":n1_2_11_0" type="internal" x="200.80" y="94.00" incLanes=":n1_2_5_0 n1_1_to_n1_2_0 n2_2_to_n1_2_0" intLanes=":n1_2_0_0 :n1_2_6_0"/>
    <junction id=":n1_3_4_0" type="internal" x="299.85" y="99.59" incLanes=":n1_3_3_0 n0_3_to_n1_3_0" intLanes=":n1_3_1_0"/>
    <junction id=":n1_4_9_0" type="internal" x="398.95" y="101.55" incLanes=":n1_4_1_0 n0_4_to_n1_4_0" intLanes=":n1_4_3_0 :n1_4_4_0 :n1_4_7_0 :n1_4_8_0"/>
    <junction id=":n1_4_10_0" type="internal" x="399.20" y="102.80" incLanes=":n1_4_2_0 n0_4_to_n1_4_0 n1_3_to_n1_4_0" intLanes=":n1_4_4_0 :n1_4_8_0"/>
    <junction id=":n1_4_11_0" type="internal" x="400.80" y="94.00" incLanes=":n1_4_5_0 n1_3_to_n1_4_0 n2_4_to_n1_4_0" intLanes=":n1_4_0_0 :n1_4_6_0"/>
    <junction id=":n1_5_9_0" type="internal" x="498.95" y="101.55" incLanes=":n1_5_1_0 n0_5_to_n1_5_0" intLanes=":n1_5_3_0 :n1_5_4_0 :n1_5_7_0 :n1_5_8_0"/>
    <junction id=":n1_5_10_0" type="internal" x="499.20" y="102.80" incLanes=":n1_5_2_0 n0_5_to_n1_5_0 n1_4_to_n1_5_0" intLanes=":n1_5_4_0 :n1_5_8_0"/>
    <junction id=":n1_5_11_0" type="internal" x="500.80" y="94.00" incLanes=":n1_5_5_0 n1_4_to_n1_5_0 n2_5_to_n1_5_0" intLanes=":n1_5_0_0 :n1_5_6_0"/>
    <junction id=":n1_6_6_0" type="internal" x="599.20" y="102.80" incLanes=":n1_6_1_0 n0_6_to_n1_6_0 n1_5_to_n1_6_0" intLanes=":n1_6_2_0 :n1_6_5_0"/>
    <junction id=":n1_6_7_0" type="internal" x="600.80" y="94.00" incLanes=":n1_6_3_0 n1_5_to_n1_6_0 n2_6_to_n1_6_0" intLanes=":n1_6_0_0 :n1_6_4_0"/>
    <junction id=":n2_0_9_0" type="internal" x="-0.96" y="203.20" incLanes=":n2_0_1_0 n1_0_to_n2_0_0" intLanes=":n2_0_4_0 :n2_0_5_0 :n2_0_6_0 :n2_0_7_0"/>
    <junction id=":n2_0_10_0" type="internal" x="-0.80" y="206.00" incLanes=":n2_0_2_0 n1_0_to_n2_0_0 n2_1_to_n2_0_0" intLanes=":n2_0_3_0 :n2_0_7_0"/>
    <junction id=":n2_0_11_0" type="internal" x="0.80" y="194.00" incLanes=":n2_0_8_0 n2_1_to_n2_0_0 n3_0_to_n2_0_0" intLanes=":n2_0_0_0 :n2_0_4_0"/>
    <junction id=":n2_1_16_0" type="internal" x="99.04" y="203.20" incLanes=":n2_1_2_0 n1_1_to_n2_1_0" intLanes=":n2_1_5_0 :n2_1_6_0 :n2_1_7_0 :n2_1_8_0 :n2_1_9_0 :n2_1_13_0 :n2_1_14_0"/>
    <junction id=":n2_1_17_0" type="internal" x="99.20" y="206.00" incLanes=":n2_1_3_0 n1_1_to_n2_1_0 n2_0_to_n2_1_0 n2_2_to_n2_1_0" intLanes=":n2_1_4_0 :n2_1_9_0 :n2_1_14_0"/>
    <junction id=":n2_1_18_0" type="internal" x="100.96" y="196.80" incLanes=":n2_1_10_0 n3_1_to_n2_1_0" intLanes=":n2_1_0_0 :n2_1_1_0 :n2_1_5_0 :n2_1_6_0 :n2_1_13_0 :n2_1_14_0 :n2_1_15_0"/>
    <junction id=":n2_1_19_0" type="internal" x="100.80" y="194.00" incLanes=":n2_1_11_0 n2_0_to_n2_1_0 n2_2_to_n2_1_0 n3_1_to_n2_1_0" intLanes=":n2_1_1_0 :n2_1_6_0 :n2_1_12_0"/>
    <junction id=":n2_2_16_0" type="internal" x="199.04" y="203.20" incLanes=":n2_2_2_0 n1_2_to_n2_2_0" intLanes=":n2_2_5_0 :n2_2_6_0 :n2_2_7_0 :n2_2_8_0 :n2_2_9_0 :n2_2_13_0 :n2_2_14_0"/>
    <junction id=":n2_2_17_0" type="internal" x="199.20" y="206.00" incLanes=":n2_2_3_0 n1_2_to_n2_2_0 n2_1_to_n2_2_0 n2_3_to_n2_2_0" intLanes=":n2_2_4_0 :n2_2_9_0 :n2_2_14_0"/>
    <junction id=":n2_2_18_0" type="internal" x="200.96" y="196.80" incLanes=":n2_2_10_0 n3_2_to_n2_2_0" intLanes=":n2_2_0_0 :n2_2_1_0 :n2_2_5_0 :n2_2_6_0 :n2_2_13_0 :n2_2_14_0 :n2_2_15_0"/>
    <junction id=":n2_2_19_0" type="internal" x="200.80" y="194.00" incLanes=":n2_2_11_0 n2_1_to_n2_2_0 n2_3_to_n2_2_0 n3_2_to_n2_2_0" intLanes=":n2_2_1_0 :n2_2_6_0 :n2_2_12_0"/>
    <junction id=":n2_3_9_0" type="internal" x="306.00" y="200.80" incLanes=":n2_3_2_0 n1_3_to_n2_3_0 n2_2_to_n2_3_0" intLanes=":n2_3_3_0 :n2_3_6_0"/>
    <junction id=":n2_3_10_0" type="internal" x="298.45" y="198.95" incLanes=":n2_3_7_0 n2_4_to_n2_3_0" intLanes=":n2_3_0_0 :n2_3_1_0 :n2_3_4_0 :n2_3_5_0"/>
    <junction id=":n2_3_11_0" type="internal" x="297.20" y="199.20" incLanes=":n2_3_8_0 n1_3_to_n2_3_0 n2_4_to_n2_3_0" intLanes=":n2_3_1_0 :n2_3_5_0"/>
    <junction id=":n2_4_16_0" type="internal" x="399.04" y="203.20" incLanes=":n2_4_2_0 n1_4_to_n2_4_0" intLanes=":n2_4_5_0 :n2_4_6_0 :n2_4_7_0 :n2_4_8_0 :n2_4_9_0 :n2_4_13_0 :n2_4_14_0"/>
    <junction id=":n2_4_17_0" type="internal" x="399.20" y="206.00" incLanes=":n2_4_3_0 n1_4_to_n2_4_0 n2_3_to_n2_4_0 n2_5_to_n2_4_0" intLanes=":n2_4_4_0 :n2_4_9_0 :n2_4_14_0"/>
    <junction id=":n2_4_18_0" type="internal" x="400.96" y="196.80" incLanes=":n2_4_10_0 n3_4_to_n2_4_0" intLanes=":n2_4_0_0 :n2_4_1_0 :n2_4_5_0 :n2_4_6_0 :n2_4_13_0 :n2_4_14_0 :n2_4_15_0"/>
    <junction id=":n2_4_19_0" type="internal" x="400.80" y="194.00" incLanes=":n2_4_11_0 n2_3_to_n2_4_0 n2_5_to_n2_4_0 n3_4_to_n2_4_0" intLanes=":n2_4_1_0 :n2_4_6_0 :n2_4_12_0"/>
    <junction id=":n2_5_16_0" type="internal" x="499.04" y="203.20" incLanes=":n2_5_2_0 n1_5_to_n2_5_0" intLanes=":n2_5_5_0 :n2_5_6_0 :n2_5_7_0 :n2_5_8_0 :n2_5_9_0 :n2_5_13_0 :n2_5_14_0"/>
    <junction id=":n2_5_17_0" type="internal" x="499.20" y="206.00" incLanes=":n2_5_3_0 n1_5_to_n2_5_0 n2_4_to_n2_5_0 n2_6_to_n2_5_0" intLanes=":n2_5_4_0 :n2_5_9_0 :n2_5_14_0"/>
    <junction id=":n2_5_18_0" type="internal" x="500.96" y="196.80" incLanes=":n2_5_10_0 n3_5_to_n2_5_0" intLanes=":n2_5_0_0 :n2_5_1_0 :n2_5_5_0 :n2_5_6_0 :n2_5_13_0 :n2_5_14_0 :n2_5_15_0"/>
    <junction id=":n2_5_19_0" type="internal" x="500.80" y="194.00" incLanes=":n2_5_11_0 n2_4_to_n2_5_0 n2_6_to_n2_5_0 n3_5_to_n2_5_0" intLanes=":n2_5_1_0 :n2_5_6_0 :n2_5_12_0"/>
    <junction id=":n2_6_9_0" type="internal" x="599.20" y="206.00" incLanes=":n2_6_2_0 n1_6_to_n2_6_0 n2_5_to_n2_6_0" intLanes=":n2_6_3_0 :n2_6_7_0"/>
    <junction id=":n2_6_10_0" type="internal" x="600.96" y="196.80" incLanes=":n2_6_4_0 n3_6_to_n2_6_0" intLanes=":n2_6_0_0 :n2_6_1_0 :n2_6_7_0 :n2_6_8_0"/>
    <junction id=":n2_6_11_0" type="internal" x="600.80" y="194.00" incLanes=":n2_6_5_0 n2_5_to_n2_6_0 n3_6_to_n2_6_0" intLanes=":n2_6_1_0 :n2_6_6_0"/>
    <junction id=":n3_0_9_0" type="internal" x="-0.96" y="303.20" incLanes=":n3_0_1_0 n2_0_to_n3_0_0" intLanes=":n3_0_4_0 :n3_0_5_0 :n3_0_6_0 :n3_0_7_0"/>
    <junction id=":n3_0_10_0" type="internal" x="-0.80" y="306.00" incLanes=":n3_0_2_0 n2_0_to_n3_0_0 n3_1_to_n3_0_0" intLanes=":n3_0_3_0 :n3_0_7_0"/>
    <junction id=":n3_0_11_0" type="internal" x="0.80" y="294.00" incLanes=":n3_0_8_0 n3_1_to_n3_0_0 n4_0_to_n3_0_0" intLanes=":n3_0_0_0 :n3_0_4_0"/>
    <junction id=":n3_1_16_0" type="internal" x="99.04" y="303.20" incLanes=":n3_1_2_0 n2_1_to_n3_1_0" intLanes=":n3_1_5_0 :n3_1_6_0 :n3_1_7_0 :n3_1_8_0 :n3_1_9_0 :n3_1_13_0 :n3_1_14_0"/>
    <junction id=":n3_1_17_0" type="internal" x="99.20" y="306.00" incLanes=":n3_1_3_0 n2_1_to_n3_1_0 n3_0_to_n3_1_0 n3_2_to_n3_1_0" intLanes=":n3_1_4_0 :n3_1_9_0 :n3_1_14_0"/>
    <junction id=":n3_1_18_0" type="internal" x="100.96" y="296.80" incLanes=":n3_1_10_0 n4_1_to_n3_1_0" intLanes=":n3_1_0_0 :n3_1_1_0 :n3_1_5_0 :n3_1_6_0 :n3_1_13_0 :n3_1_14_0 :n3_1_15_0"/>
    <junction id=":n3_1_19_0" type="internal" x="100.80" y="294.00" incLanes=":n3_1_11_0 n3_0_to_n3_1_0 n3_2_to_n3_1_0 n4_1_to_n3_1_0" intLanes=":n3_1_1_0 :n3_1_6_0 :n3_1_12_0"/>
    <junction id=":n3_2_16_0" type="internal" x="199.04" y="303.20" incLanes=":n3_2_2_0 n2_2_to_n3_2_0" intLanes=":n3_2_5_0 :n3_2_6_0 :n3_2_7_0 :n3_2_8_0 :n3_2_9_0 :n3_2_13_0 :n3_2_14_0"/>
    <junction id=":n3_2_17_0" type="internal" x="199.20" y="306.00" incLanes=":n3_2_3_0 n2_2_to_n3_2_0 n3_1_to_n3_2_0 n3_3_to_n3_2_0" intLanes=":n3_2_4_0 :n3_2_9_0 :n3_2_14_0"/>
    <junction id=":n3_2_18_0" type="internal" x="200.96" y="296.80" incLanes=":n3_2_10_0 n4_2_to_n3_2_0" intLanes=":n3_2_0_0 :n3_2_1_0 :n3_2_5_0 :n3_2_6_0 :n3_2_13_0 :n3_2_14_0 :n3_2_15_0"/>
    <junction id=":n3_2_19_0" type="internal" x="200.80" y="294.00" incLanes=":n3_2_11_0 n3_1_to_n3_2_0 n3_3_to_n3_2_0 n4_2_to_n3_2_0" intLanes=":n3_2_1_0 :n3_2_6_0 :n3_2_12_0"/>
    <junction id=":n3_3_9_0" type="internal" x="306.00" y="300.80" incLanes=":n3_3_2_0 n2_3_to_n3_3_0 n3_2_to_n3_3_0" intLanes=":n3_3_3_0 :n3_3_6_0"/>
    <junction id=":n3_3_10_0" type="internal" x="298.45" y="298.95" incLanes=":n3_3_7_0 n3_4_to_n3_3_0" intLanes=":n3_3_0_0 :n3_3_1_0 :n3_3_4_0 :n3_3_5_0"/>
    <junction id=":n3_3_11_0" type="internal" x="297.20" y="299.20" incLanes=":n3_3_8_0 n2_3_to_n3_3_0 n3_4_to_n3_3_0" intLanes=":n3_3_1_0 :n3_3_5_0"/>
    <junction id=":n3_4_16_0" type="internal" x="399.04" y="303.20" incLanes=":n3_4_2_0 n2_4_to_n3_4_0" intLanes=":n3_4_5_0 :n3_4_6_0 :n3_4_7_0 :n3_4_8_0 :n3_4_9_0 :n3_4_13_0 :n3_4_14_0"/>
    <junction id=":n3_4_17_0" type="internal" x="399.20" y="306.00" incLanes=":n3_4_3_0 n2_4_to_n3_4_0 n3_3_to_n3_4_0 n3_5_to_n3_4_0" intLanes=":n3_4_4_0 :n3_4_9_0 :n3_4_14_0"/>
    <junction id=":n3_4_18_0" type="internal" x="400.96" y="296.80" incLanes=":n3_4_10_0 n4_4_to_n3_4_0" intLanes=":n3_4_0_0 :n3_4_1_0 :n3_4_5_0 :n3_4_6_0 :n3_4_13_0 :n3_4_14_0 :n3_4_15_0"/>
    <junction id=":n3_4_19_0" type="internal" x="400.80" y="294.00" incLanes=":n3_4_11_0 n3_3_to_n3_4_0 n3_5_to_n3_4_0 n4_4_to_n3_4_0" intLanes=":n3_4_1_0 :n3_4_6_0 :n3_4_12_0"/>
    <junction id=":n3_5_16_0" type="internal" x="499.04" y="303.20" incLanes=":n3_5_2_0 n2_5_to_n3_5_0" intLanes=":n3_5_5_0 :n3_5_6_0 :n3_5_7_0 :n3_5_8_0 :n3_5_9_0 :n3_5_13_0 :n3_5_14_0"/>
    <junction id=":n3_5_17_0" type="internal" x="499.20" y="306.00" incLanes=":n3_5_3_0 n2_5_to_n3_5_0 n3_4_to_n3_5_0 n3_6_to_n3_5_0" intLanes=":n3_5_4_0 :n3_5_9_0 :n3_5_14_0"/>
    <junction id=":n3_5_18_0" type="internal" x="500.96" y="296.80" incLanes=":n3_5_10_0 n4_5_to_n3_5_0" intLanes=":n3_5_0_0 :n3_5_1_0 :n3_5_5_0 :n3_5_6_0 :n3_5_13_0 :n3_5_14_0 :n3_5_15_0"/>
    <junction id=":n3_5_19_0" type="internal" x="500.80" y="294.00" incLanes=":n3_5_11_0 n3_4_to_n3_5_0 n3_6_to_n3_5_0 n4_5_to_n3_5_0" intLanes=":n3_5_1_0 :n3_5_6_0 :n3_5_12_0"/>
    <junction id=":n3_6_9_0" type="internal" x="599.20" y="306.00" incLanes=":n3_6_2_0 n2_6_to_n3_6_0 n3_5_to_n3_6_0" intLanes=":n3_6_3_0 :n3_6_7_0"/>
    <junction id=":n3_6_10_0" type="internal" x="600.96" y="296.80" incLanes=":n3_6_4_0 n4_6_to_n3_6_0" intLanes=":n3_6_0_0 :n3_6_1_0 :n3_6_7_0 :n3_6_8_0"/>
    <junction id=":n3_6_11_0" type="internal" x="600.80" y="294.00" incLanes=":n3_6_5_0 n3_5_to_n3_6_0 n4_6_to_n3_6_0" intLanes=":n3_6_1_0 :n3_6_6_0"/>
    <junction id=":n4_0_6_0" type="internal" x="-0.80" y="406.00" incLanes=":n4_0_1_0 n3_0_to_n4_0_0 n4_1_to_n4_0_0" intLanes=":n4_0_2_0 :n4_0_4_0"/>
    <junction id=":n4_0_7_0" type="internal" x="0.80" y="397.20" incLanes=":n4_0_5_0 n4_1_to_n4_0_0 n5_0_to_n4_0_0" intLanes=":n4_0_0_0 :n4_0_3_0"/>
    <junction id=":n4_1_9_0" type="internal" x="99.20" y="406.00" incLanes=":n4_1_2_0 n3_1_to_n4_1_0 n4_2_to_n4_1_0" intLanes=":n4_1_3_0 :n4_1_6_0"/>
    <junction id=":n4_1_10_0" type="internal" x="101.05" y="398.45" incLanes=":n4_1_7_0 n5_1_to_n4_1_0" intLanes=":n4_1_0_0 :n4_1_1_0 :n4_1_4_0 :n4_1_5_0"/>
    <junction id=":n4_1_11_0" type="internal" x="100.80" y="397.20" incLanes=":n4_1_8_0 n4_2_to_n4_1_0 n5_1_to_n4_1_0" intLanes=":n4_1_1_0 :n4_1_5_0"/>
    <junction id=":n4_2_9_0" type="internal" x="199.20" y="406.00" incLanes=":n4_2_2_0 n3_2_to_n4_2_0 n4_3_to_n4_2_0" intLanes=":n4_2_3_0 :n4_2_6_0"/>
    <junction id=":n4_2_10_0" type="internal" x="201.05" y="398.45" incLanes=":n4_2_7_0 n5_2_to_n4_2_0" intLanes=":n4_2_0_0 :n4_2_1_0 :n4_2_4_0 :n4_2_5_0"/>
    <junction id=":n4_2_11_0" type="internal" x="200.80" y="397.20" incLanes=":n4_2_8_0 n4_3_to_n4_2_0 n5_2_to_n4_2_0" intLanes=":n4_2_1_0 :n4_2_5_0"/>
    <junction id=":n4_3_4_0" type="internal" x="300.41" y="399.85" incLanes=":n4_3_3_0 n4_4_to_n4_3_0" intLanes=":n4_3_1_0"/>
    <junction id=":n4_4_9_0" type="internal" x="399.20" y="406.00" incLanes=":n4_4_2_0 n3_4_to_n4_4_0 n4_5_to_n4_4_0" intLanes=":n4_4_3_0 :n4_4_6_0"/>
    <junction id=":n4_4_10_0" type="internal" x="401.05" y="398.45" incLanes=":n4_4_7_0 n5_4_to_n4_4_0" intLanes=":n4_4_0_0 :n4_4_1_0 :n4_4_4_0 :n4_4_5_0"/>
    <junction id=":n4_4_11_0" type="internal" x="400.80" y="397.20" incLanes=":n4_4_8_0 n4_5_to_n4_4_0 n5_4_to_n4_4_0" intLanes=":n4_4_1_0 :n4_4_5_0"/>
    <junction id=":n4_5_9_0" type="internal" x="499.20" y="406.00" incLanes=":n4_5_2_0 n3_5_to_n4_5_0 n4_6_to_n4_5_0" intLanes=":n4_5_3_0 :n4_5_6_0"/>
    <junction id=":n4_5_10_0" type="internal" x="501.05" y="398.45" incLanes=":n4_5_7_0 n5_5_to_n4_5_0" intLanes=":n4_5_0_0 :n4_5_1_0 :n4_5_4_0 :n4_5_5_0"/>
    <junction id=":n4_5_11_0" type="internal" x="500.80" y="397.20" incLanes=":n4_5_8_0 n4_6_to_n4_5_0 n5_5_to_n4_5_0" intLanes=":n4_5_1_0 :n4_5_5_0"/>
    <junction id=":n4_6_6_0" type="internal" x="599.20" y="406.00" incLanes=":n4_6_2_0 n3_6_to_n4_6_0" intLanes=":n4_6_3_0"/>
    <junction id=":n4_6_7_0" type="internal" x="601.05" y="398.45" incLanes=":n4_6_4_0 n5_6_to_n4_6_0" intLanes=":n4_6_0_0 :n4_6_1_0"/>
    <junction id=":n4_6_8_0" type="internal" x="600.80" y="397.20" incLanes=":n4_6_5_0 n5_6_to_n4_6_0" intLanes=":n4_6_1_0"/>
    <junction id=":n5_1_9_0" type="internal" x="103.20" y="500.96" incLanes=":n5_1_1_0 n5_0_to_n5_1_0" intLanes=":n5_1_4_0 :n5_1_5_0 :n5_1_6_0 :n5_1_7_0"/>
    <junction id=":n5_1_10_0" type="internal" x="106.00" y="500.80" incLanes=":n5_1_2_0 n4_1_to_n5_1_0 n5_0_to_n5_1_0" intLanes=":n5_1_3_0 :n5_1_7_0"/>
    <junction id=":n5_1_11_0" type="internal" x="94.00" y="499.20" incLanes=":n5_1_8_0 n4_1_to_n5_1_0 n5_2_to_n5_1_0" intLanes=":n5_1_0_0 :n5_1_4_0"/>
    <junction id=":n5_2_9_0" type="internal" x="203.20" y="500.96" incLanes=":n5_2_1_0 n5_1_to_n5_2_0" intLanes=":n5_2_4_0 :n5_2_5_0 :n5_2_6_0 :n5_2_7_0"/>
    <junction id=":n5_2_10_0" type="internal" x="206.00" y="500.80" incLanes=":n5_2_2_0 n4_2_to_n5_2_0 n5_1_to_n5_2_0" intLanes=":n5_2_3_0 :n5_2_7_0"/>
    <junction id=":n5_2_11_0" type="internal" x="194.00" y="499.20" incLanes=":n5_2_8_0 n4_2_to_n5_2_0 n5_3_to_n5_2_0" intLanes=":n5_2_0_0 :n5_2_4_0"/>
    <junction id=":n5_3_6_0" type="internal" x="306.00" y="500.80" incLanes=":n5_3_1_0 n4_3_to_n5_3_0 n5_2_to_n5_3_0" intLanes=":n5_3_2_0 :n5_3_4_0"/>
    <junction id=":n5_3_7_0" type="internal" x="297.20" y="499.20" incLanes=":n5_3_5_0 n4_3_to_n5_3_0 n5_4_to_n5_3_0" intLanes=":n5_3_0_0 :n5_3_3_0"/>
    <junction id=":n5_4_9_0" type="internal" x="403.20" y="500.96" incLanes=":n5_4_1_0 n5_3_to_n5_4_0" intLanes=":n5_4_4_0 :n5_4_5_0 :n5_4_6_0 :n5_4_7_0"/>
    <junction id=":n5_4_10_0" type="internal" x="406.00" y="500.80" incLanes=":n5_4_2_0 n4_4_to_n5_4_0 n5_3_to_n5_4_0" intLanes=":n5_4_3_0 :n5_4_7_0"/>
    <junction id=":n5_4_11_0" type="internal" x="394.00" y="499.20" incLanes=":n5_4_8_0 n4_4_to_n5_4_0 n5_5_to_n5_4_0" intLanes=":n5_4_0_0 :n5_4_4_0"/>
    <junction id=":n5_5_9_0" type="internal" x="503.20" y="500.96" incLanes=":n5_5_1_0 n5_4_to_n5_5_0" intLanes=":n5_5_4_0 :n5_5_5_0 :n5_5_6_0 :n5_5_7_0"/>
    <junction id=":n5_5_10_0" type="internal" x="506.00" y="500.80" incLanes=":n5_5_2_0 n4_5_to_n5_5_0 n5_4_to_n5_5_0" intLanes=":n5_5_3_0 :n5_5_7_0"/>
    <junction id=":n5_5_11_0" type="internal" x="494.00" y="499.20" incLanes=":n5_5_8_0 n4_5_to_n5_5_0 n5_6_to_n5_5_0" intLanes=":n5_5_0_0 :n5_5_4_0"/>

    <connection from="n0_0_to_n0_1" to="n0_1_to_n0_2" fromLane="0" toLane="0" via=":n0_1_6_0" dir="s" state="M"/>
    <connection from="n0_0_to_n0_1" to="n0_1_to_n1_1" fromLane="0" toLane="0" via=":n0_1_7_0" dir="l" state="m"/>
    <connection from="n0_0_to_n0_1" to="n0_1_to_n0_0" fromLane="0" toLane="0" via=":n0_1_8_0" dir="t" state="m"/>
    <connection from="n0_0_to_n1_0" to="n1_0_to_n1_1" fromLane="0" toLane="0" via=":n1_0_3_0" dir="r" state="M"/>
    <connection from="n0_0_to_n1_0" to="n1_0_to_n2_0" fromLane="0" toLane="0" via=":n1_0_4_0" dir="s" state="M"/>
    <connection from="n0_0_to_n1_0" to="n1_0_to_n0_0" fromLane="0" toLane="0" via=":n1_0_5_0" dir="t" state="m"/>
    <connection from="n0_1_to_n0_0" to="n0_0_to_n1_0" fromLane="0" toLane="0" via=":n0_0_1_0" dir="r" state="M"/>
    <connection from="n0_1_to_n0_2" to="n0_2_to_n0_3" fromLane="0" toLane="0" via=":n0_2_6_0" dir="s" state="M"/>
    <connection from="n0_1_to_n0_2" to="n0_2_to_n1_2" fromLane="0" toLane="0" via=":n0_2_7_0" dir="l" state="m"/>
    <connection from="n0_1_to_n0_2" to="n0_2_to_n0_1" fromLane="0" toLane="0" via=":n0_2_8_0" dir="t" state="m"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n1_2" fromLane="0" toLane="0" via=":n1_1_3_0" dir="r" state="M"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n2_1" fromLane="0" toLane="0" via=":n1_1_4_0" dir="s" state="M"/>
    <connection from="n0_1_to_n1_1" to="n1_1_to_n0_1" fromLane="0" toLane="0" via=":n1_1_5_0" dir="t" state="m"/>
    <connection from="n0_2_to_n0_1" to="n0_1_to_n1_1" fromLane="0" toLane="0" via=":n0_1_3_0" dir="r" state="M"/>
    <connection from="n0_2_to_n0_1" to="n0_1_to_n0_0" fromLane="0" toLane="0" via=":n0_1_4_0" dir="s" state="M"/>
    <connection from="n0_2_to_n0_1" to="n0_1_to_n0_2" fromLane="0" toLane="0" via=":n0_1_5_0" dir="t" state="m"/>
    <connection from="n0_2_to_n0_3" to="n0_3_to_n0_4" fromLane="0" toLane="0" via=":n0_3_3_0" dir="s" state="M"/>
    <connection from="n0_2_to_n0_3" to="n0_3_to_n1_3" fromLane="0" toLane="0" via=":n0_3_4_0" dir="l" state="m"/>
    <connection from="n0_2_to_n0_3" to="n0_3_to_n0_2" fromLane="0" toLane="0" via=":n0_3_5_0" dir="t" state="m"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n1_3" fromLane="0" toLane="0" via=":n1_2_3_0" dir="r" state="M"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n2_2" fromLane="0" toLane="0" via=":n1_2_4_0" dir="s" state="M"/>
    <connection from="n0_2_to_n1_2" to="n1_2_to_n0_2" fromLane="0" toLane="0" via=":n1_2_5_0" dir="t" state="m"/>
    <connection from="n0_3_to_n0_2" to="n0_2_to_n1_2" fromLane="0" toLane="0" via=":n0_2_3_0" dir="r" state="M"/>
    <connection from="n0_3_to_n0_2" to="n0_2_to_n0_1" fromLane="0" toLane="0" via=":n0_2_4_0" dir="s" state="M"/>
    <connection from="n0_3_to_n0_2" to="n0_2_to_n0_3" fromLane="0" toLane="0" via=":n0_2_5_0" dir="t" state="m"/>
    <connection from="n0_3_to_n0_4" to="n0_4_to_n0_5" fromLane="0" toLane="0" via=":n0_4_6_0" dir="s" state="M"/>
    <connection from="n0_3_to_n0_4" to="n0_4_to_n1_4" fromLane="0" toLane="0" via=":n0_4_7_0" dir="l" state="m"/>
    <connection from="n0_3_to_n0_4" to="n0_4_to_n0_3" fromLane="0" toLane="0" via=":n0_4_8_0" dir="t" state="m"/>
    <connection from="n0_3_to_n1_3" to="n1_3_to_n1_4" fromLane="0" toLane="0" via=":n1_3_0_0" dir="r" state="M"/>
    <connection from="n0_3_to_n1_3" to="n1_3_to_n2_3" fromLane="0" toLane="0" via=":n1_3_1_0" dir="s" state="M"/>
    <connection from="n0_4_to_n0_3" to="n0_3_to_n1_3" fromLane="0" toLane="0" via=":n0_3_0_0" dir="r" state="M"/>
    <connection from="n0_4_to_n0_3" to="n0_3_to_n0_2" fromLane="0" toLane="0" via=":n0_3_1_0" dir="s" state="M"/>
    <connection from="n0_4_to_n0_3" to="n0_3_to_n0_4" fromLane="0" toLane="0" via=":n0_3_2_0" dir="t" state="m"/>
    <connection from="n0_4_to_n0_5" to="n0_5_to_n0_6" fromLane="0" toLane="0" via=":n0_5_6_0" dir="s" state="M"/>
    <connection from="n0_4_to_n0_5" to="n0_5_to_n1_5" fromLane="0" toLane="0" via=":n0_5_7_0" dir="l" state="m"/>
    <connection from="n0_4_to_n0_5" to="n0_5_to_n0_4" fromLane="0" toLane="0" via=":n0_5_8_0" dir="t" state="m"/>
    <connection from="n0_4_to_n1_4" to="n1_4_to_n1_5" fromLane="0" toLane="0" via=":n1_4_3_0" dir="r" state="M"/>
    <connection from="n0_4_to_n1_4" to="n1_4_to_n2_4" fromLane="0" toLane="0" via=":n1_4_4_0" dir="s" state="M"/>
    <connection from="n0_4_to_n1_4" to="n1_4_to_n0_4" fromLane="0" toLane="0" via=":n1_4_5_0" dir="t" state="m"/>
    <connection from="n0_5_to_n0_4" to="n0_4_to_n1_4" fromLane="0" toLane="0" via=":n0_4_3_0" dir="r" state="M"/>
    <connection from="n0_5_to_n0_4" to="n0_4_to_n0_3" fromLane="0" toLane="0" via=":n0_4_4_0" dir="s" state="M"/>
    <connection from="n0_5_to_n0_4" to="n0_4_to_n0_5" fromLane="0" toLane="0" via=":n0_4_5_0" dir="t" state="m"/>
    <connection from="n0_5_to_n0_6" to="n0_6_to_n1_6" fromLane="0" toLane="0" via=":n0_6_1_0" dir="l" state="M"/>
    <connection from="n0_5_to_n1_5" to="n1_5_to_n1_6" fromLane="0" toLane="0" via=":n1_5_3_0" dir="r" state="M"/>
    <connection from="n0_5_to_n1_5" to="n1_5_to_n2_5" fromLane="0" toLane="0" via=":n1_5_4_0" dir="s" state="M"/>
    <connection from="n0_5_to_n1_5" to="n1_5_to_n0_5" fromLane="0" toLane="0" via=":n1_5_5_0" dir="t" state="m"/>
    <connection from="n0_6_to_n0_5" to="n0_5_to_n1_5" fromLane="0" toLane="0" via=":n0_5_3_0" dir="r" state="M"/>
    <connection from="n0_6_to_n0_5" to="n0_5_to_n0_4" fromLane="0" toLane="0" via=":n0_5_4_0" dir="s" state="M"/>
    <connection from="n0_6_to_n0_5" to="n0_5_to_n0_6" fromLane="0" toLane="0" via=":n0_5_5_0" dir="t" state="m"/>
    <connection from="n0_6_to_n1_6" to="n1_6_to_n2_6" fromLane="0" toLane="0" via=":n1_6_2_0" dir="s" state="M"/>
    <connection from="n0_6_to_n1_6" to="n1_6_to_n0_6" fromLane="0" toLane="0" via=":n1_6_3_0" dir="t" state="m"/>
    <connection from="n1_0_to_n0_0" to="n0_0_to_n0_1" fromLane="0" toLane="0" via=":n0_0_0_0" dir="l" state="M"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n0_1" fromLane="0" toLane="0" via=":n1_1_6_0" dir="r" state="m"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n1_2" fromLane="0" toLane="0" via=":n1_1_7_0" dir="s" state="m"/>
    <connection from="n1_0_to_n1_1" to="n1_1_to_n2_1" fromLane="0" toLane="0" via=":n1_1_8_0" dir="l" state="m"/>
    <connection from="n1_0_to_n2_0" to="n2_0_to_n2_1" fromLane="0" toLane="0" via=":n2_0_6_0" dir="r" state="M"/>
    <connection from="n1_0_to_n2_0" to="n2_0_to_n3_0" fromLane="0" toLane="0" via=":n2_0_7_0" dir="s" state="M"/>
    <connection from="n1_0_to_n2_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" via=":n2_0_8_0" dir="t" state="m"/>
    <connection from="n1_1_to_n0_1" to="n0_1_to_n0_0" fromLane="0" toLane="0" via=":n0_1_0_0" dir="r" state="m"/>
    <connection from="n1_1_to_n0_1" to="n0_1_to_n0_2" fromLane="0" toLane="0" via=":n0_1_1_0" dir="l" state="m"/>
    <connection from="n1_1_to_n0_1" to="n0_1_to_n1_1" fromLane="0" toLane="0" via=":n0_1_2_0" dir="t" state="m"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n0_2" fromLane="0" toLane="0" via=":n1_2_6_0" dir="r" state="m"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n1_3" fromLane="0" toLane="0" via=":n1_2_7_0" dir="s" state="m"/>
    <connection from="n1_1_to_n1_2" to="n1_2_to_n2_2" fromLane="0" toLane="0" via=":n1_2_8_0" dir="l" state="m"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_8_0" dir="r" state="M"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_9_0" dir="s" state="M"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_10_0" dir="l" state="m"/>
    <connection from="n1_1_to_n2_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_11_0" dir="t" state="m"/>
    <connection from="n1_2_to_n0_2" to="n0_2_to_n0_1" fromLane="0" toLane="0" via=":n0_2_0_0" dir="r" state="m"/>
    <connection from="n1_2_to_n0_2" to="n0_2_to_n0_3" fromLane="0" toLane="0" via=":n0_2_1_0" dir="l" state="m"/>
    <connection from="n1_2_to_n0_2" to="n0_2_to_n1_2" fromLane="0" toLane="0" via=":n0_2_2_0" dir="t" state="m"/>
    <connection from="n1_2_to_n1_3" to="n1_3_to_n1_4" fromLane="0" toLane="0" via=":n1_3_2_0" dir="s" state="m"/>
    <connection from="n1_2_to_n1_3" to="n1_3_to_n2_3" fromLane="0" toLane="0" via=":n1_3_3_0" dir="l" state="m"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_8_0" dir="r" state="M"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n3_2" fromLane="0" toLane="0" via=":n2_2_9_0" dir="s" state="M"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_10_0" dir="l" state="m"/>
    <connection from="n1_2_to_n2_2" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_11_0" dir="t" state="m"/>
    <connection from="n1_3_to_n1_4" to="n1_4_to_n0_4" fromLane="0" toLane="0" via=":n1_4_6_0" dir="r" state="m"/>
    <connection from="n1_3_to_n1_4" to="n1_4_to_n1_5" fromLane="0" toLane="0" via=":n1_4_7_0" dir="s" state="m"/>
    <connection from="n1_3_to_n1_4" to="n1_4_to_n2_4" fromLane="0" toLane="0" via=":n1_4_8_0" dir="l" state="m"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n2_4" fromLane="0" toLane="0" via=":n2_3_3_0" dir="r" state="m"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n3_3" fromLane="0" toLane="0" via=":n2_3_4_0" dir="s" state="m"/>
    <connection from="n1_3_to_n2_3" to="n2_3_to_n2_2" fromLane="0" toLane="0" via=":n2_3_5_0" dir="l" state="m"/>
    <connection from="n1_4_to_n0_4" to="n0_4_to_n0_3" fromLane="0" toLane="0" via=":n0_4_0_0" dir="r" state="m"/>
    <connection from="n1_4_to_n0_4" to="n0_4_to_n0_5" fromLane="0" toLane="0" via=":n0_4_1_0" dir="l" state="m"/>
    <connection from="n1_4_to_n0_4" to="n0_4_to_n1_4" fromLane="0" toLane="0" via=":n0_4_2_0" dir="t" state="m"/>
    <connection from="n1_4_to_n1_5" to="n1_5_to_n0_5" fromLane="0" toLane="0" via=":n1_5_6_0" dir="r" state="m"/>
    <connection from="n1_4_to_n1_5" to="n1_5_to_n1_6" fromLane="0" toLane="0" via=":n1_5_7_0" dir="s" state="m"/>
    <connection from="n1_4_to_n1_5" to="n1_5_to_n2_5" fromLane="0" toLane="0" via=":n1_5_8_0" dir="l" state="m"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n2_5" fromLane="0" toLane="0" via=":n2_4_8_0" dir="r" state="M"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_9_0" dir="s" state="M"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n2_3" fromLane="0" toLane="0" via=":n2_4_10_0" dir="l" state="m"/>
    <connection from="n1_4_to_n2_4" to="n2_4_to_n1_4" fromLane="0" toLane="0" via=":n2_4_11_0" dir="t" state="m"/>
    <connection from="n1_5_to_n0_5" to="n0_5_to_n0_4" fromLane="0" toLane="0" via=":n0_5_0_0" dir="r" state="m"/>
    <connection from="n1_5_to_n0_5" to="n0_5_to_n0_6" fromLane="0" toLane="0" via=":n0_5_1_0" dir="l" state="m"/>
    <connection from="n1_5_to_n0_5" to="n0_5_to_n1_5" fromLane="0" toLane="0" via=":n0_5_2_0" dir="t" state="m"/>
    <connection from="n1_5_to_n1_6" to="n1_6_to_n0_6" fromLane="0" toLane="0" via=":n1_6_4_0" dir="r" state="m"/>
    <connection from="n1_5_to_n1_6" to="n1_6_to_n2_6" fromLane="0" toLane="0" via=":n1_6_5_0" dir="l" state="m"/>
    <connection from="n1_5_to_n2_5" to="n2_5_to_n2_6" fromLane="0" toLane="0" via=":n2_5_8_0" dir="r" state="M"/>
    <connection from="n1_5_to_n2_5" to="n2_5_to_n3_5" fromLane="0" toLane="0" via=":n2_5_9_0" dir="s" state="M"/>
    <connection from="n1_5_to_n2_5" to="n2_5_to_n2_4" fromLane="0" toLane="0" via=":n2_5_10_0" dir="l" state="m"/>
    <connection from="n1_5_to_n2_5" to="n2_5_to_n1_5" fromLane="0" toLane="0" via=":n2_5_11_0" dir="t" state="m"/>
    <connection from="n1_6_to_n0_6" to="n0_6_to_n0_5" fromLane="0" toLane="0" via=":n0_6_0_0" dir="r" state="M"/>
    <connection from="n1_6_to_n2_6" to="n2_6_to_n3_6" fromLane="0" toLane="0" via=":n2_6_3_0" dir="s" state="M"/>
    <connection from="n1_6_to_n2_6" to="n2_6_to_n2_5" fromLane="0" toLane="0" via=":n2_6_4_0" dir="l" state="m"/>
    <connection from="n1_6_to_n2_6" to="n2_6_to_n1_6" fromLane="0" toLane="0" via=":n2_6_5_0" dir="t" state="m"/>
    <connection from="n2_0_to_n1_0" to="n1_0_to_n0_0" fromLane="0" toLane="0" via=":n1_0_0_0" dir="s" state="M"/>
    <connection from="n2_0_to_n1_0" to="n1_0_to_n1_1" fromLane="0" toLane="0" via=":n1_0_1_0" dir="l" state="m"/>
    <connection from="n2_0_to_n1_0" to="n1_0_to_n2_0" fromLane="0" toLane="0" via=":n1_0_2_0" dir="t" state="m"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_12_0" dir="r" state="m"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_13_0" dir="s" state="m"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_14_0" dir="l" state="m"/>
    <connection from="n2_0_to_n2_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_15_0" dir="t" state="m"/>
    <connection from="n2_0_to_n3_0" to="n3_0_to_n3_1" fromLane="0" toLane="0" via=":n3_0_6_0" dir="r" state="M"/>
    <connection from="n2_0_to_n3_0" to="n3_0_to_n4_0" fromLane="0" toLane="0" via=":n3_0_7_0" dir="s" state="M"/>
    <connection from="n2_0_to_n3_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" via=":n3_0_8_0" dir="t" state="m"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n0_1" fromLane="0" toLane="0" via=":n1_1_0_0" dir="s" state="M"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n1_2" fromLane="0" toLane="0" via=":n1_1_1_0" dir="l" state="m"/>
    <connection from="n2_1_to_n1_1" to="n1_1_to_n2_1" fromLane="0" toLane="0" via=":n1_1_2_0" dir="t" state="m"/>
    <connection from="n2_1_to_n2_0" to="n2_0_to_n3_0" fromLane="0" toLane="0" via=":n2_0_3_0" dir="r" state="m"/>
    <connection from="n2_1_to_n2_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" via=":n2_0_4_0" dir="l" state="m"/>
    <connection from="n2_1_to_n2_0" to="n2_0_to_n2_1" fromLane="0" toLane="0" via=":n2_0_5_0" dir="t" state="m"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_12_0" dir="r" state="m"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_13_0" dir="s" state="m"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n3_2" fromLane="0" toLane="0" via=":n2_2_14_0" dir="l" state="m"/>
    <connection from="n2_1_to_n2_2" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_15_0" dir="t" state="m"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_8_0" dir="r" state="M"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_9_0" dir="s" state="M"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_10_0" dir="l" state="m"/>
    <connection from="n2_1_to_n3_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_11_0" dir="t" state="m"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n0_2" fromLane="0" toLane="0" via=":n1_2_0_0" dir="s" state="M"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n1_3" fromLane="0" toLane="0" via=":n1_2_1_0" dir="l" state="m"/>
    <connection from="n2_2_to_n1_2" to="n1_2_to_n2_2" fromLane="0" toLane="0" via=":n1_2_2_0" dir="t" state="m"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_4_0" dir="r" state="m"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_5_0" dir="s" state="m"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_6_0" dir="l" state="m"/>
    <connection from="n2_2_to_n2_1" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_7_0" dir="t" state="m"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n2_4" fromLane="0" toLane="0" via=":n2_3_6_0" dir="s" state="M"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n3_3" fromLane="0" toLane="0" via=":n2_3_7_0" dir="l" state="m"/>
    <connection from="n2_2_to_n2_3" to="n2_3_to_n2_2" fromLane="0" toLane="0" via=":n2_3_8_0" dir="t" state="m"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_8_0" dir="r" state="M"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_9_0" dir="s" state="M"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_10_0" dir="l" state="m"/>
    <connection from="n2_2_to_n3_2" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_11_0" dir="t" state="m"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n3_2" fromLane="0" toLane="0" via=":n2_2_4_0" dir="r" state="m"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_5_0" dir="s" state="m"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_6_0" dir="l" state="m"/>
    <connection from="n2_3_to_n2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_7_0" dir="t" state="m"/>
    <connection from="n2_3_to_n2_4" to="n2_4_to_n1_4" fromLane="0" toLane="0" via=":n2_4_12_0" dir="r" state="m"/>
    <connection from="n2_3_to_n2_4" to="n2_4_to_n2_5" fromLane="0" toLane="0" via=":n2_4_13_0" dir="s" state="m"/>
    <connection from="n2_3_to_n2_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_14_0" dir="l" state="m"/>
    <connection from="n2_3_to_n2_4" to="n2_4_to_n2_3" fromLane="0" toLane="0" via=":n2_4_15_0" dir="t" state="m"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n3_4" fromLane="0" toLane="0" via=":n3_3_3_0" dir="r" state="m"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n4_3" fromLane="0" toLane="0" via=":n3_3_4_0" dir="s" state="m"/>
    <connection from="n2_3_to_n3_3" to="n3_3_to_n3_2" fromLane="0" toLane="0" via=":n3_3_5_0" dir="l" state="m"/>
    <connection from="n2_4_to_n1_4" to="n1_4_to_n0_4" fromLane="0" toLane="0" via=":n1_4_0_0" dir="s" state="M"/>
    <connection from="n2_4_to_n1_4" to="n1_4_to_n1_5" fromLane="0" toLane="0" via=":n1_4_1_0" dir="l" state="m"/>
    <connection from="n2_4_to_n1_4" to="n1_4_to_n2_4" fromLane="0" toLane="0" via=":n1_4_2_0" dir="t" state="m"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n3_3" fromLane="0" toLane="0" via=":n2_3_0_0" dir="r" state="M"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n2_2" fromLane="0" toLane="0" via=":n2_3_1_0" dir="s" state="M"/>
    <connection from="n2_4_to_n2_3" to="n2_3_to_n2_4" fromLane="0" toLane="0" via=":n2_3_2_0" dir="t" state="m"/>
    <connection from="n2_4_to_n2_5" to="n2_5_to_n1_5" fromLane="0" toLane="0" via=":n2_5_12_0" dir="r" state="m"/>
    <connection from="n2_4_to_n2_5" to="n2_5_to_n2_6" fromLane="0" toLane="0" via=":n2_5_13_0" dir="s" state="m"/>
    <connection from="n2_4_to_n2_5" to="n2_5_to_n3_5" fromLane="0" toLane="0" via=":n2_5_14_0" dir="l" state="m"/>
    <connection from="n2_4_to_n2_5" to="n2_5_to_n2_4" fromLane="0" toLane="0" via=":n2_5_15_0" dir="t" state="m"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n3_5" fromLane="0" toLane="0" via=":n3_4_8_0" dir="r" state="M"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_9_0" dir="s" state="M"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n3_3" fromLane="0" toLane="0" via=":n3_4_10_0" dir="l" state="m"/>
    <connection from="n2_4_to_n3_4" to="n3_4_to_n2_4" fromLane="0" toLane="0" via=":n3_4_11_0" dir="t" state="m"/>
    <connection from="n2_5_to_n1_5" to="n1_5_to_n0_5" fromLane="0" toLane="0" via=":n1_5_0_0" dir="s" state="M"/>
    <connection from="n2_5_to_n1_5" to="n1_5_to_n1_6" fromLane="0" toLane="0" via=":n1_5_1_0" dir="l" state="m"/>
    <connection from="n2_5_to_n1_5" to="n1_5_to_n2_5" fromLane="0" toLane="0" via=":n1_5_2_0" dir="t" state="m"/>
    <connection from="n2_5_to_n2_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_4_0" dir="r" state="m"/>
    <connection from="n2_5_to_n2_4" to="n2_4_to_n2_3" fromLane="0" toLane="0" via=":n2_4_5_0" dir="s" state="m"/>
    <connection from="n2_5_to_n2_4" to="n2_4_to_n1_4" fromLane="0" toLane="0" via=":n2_4_6_0" dir="l" state="m"/>
    <connection from="n2_5_to_n2_4" to="n2_4_to_n2_5" fromLane="0" toLane="0" via=":n2_4_7_0" dir="t" state="m"/>
    <connection from="n2_5_to_n2_6" to="n2_6_to_n1_6" fromLane="0" toLane="0" via=":n2_6_6_0" dir="r" state="m"/>
    <connection from="n2_5_to_n2_6" to="n2_6_to_n3_6" fromLane="0" toLane="0" via=":n2_6_7_0" dir="l" state="m"/>
    <connection from="n2_5_to_n2_6" to="n2_6_to_n2_5" fromLane="0" toLane="0" via=":n2_6_8_0" dir="t" state="m"/>
    <connection from="n2_5_to_n3_5" to="n3_5_to_n3_6" fromLane="0" toLane="0" via=":n3_5_8_0" dir="r" state="M"/>
    <connection from="n2_5_to_n3_5" to="n3_5_to_n4_5" fromLane="0" toLane="0" via=":n3_5_9_0" dir="s" state="M"/>
    <connection from="n2_5_to_n3_5" to="n3_5_to_n3_4" fromLane="0" toLane="0" via=":n3_5_10_0" dir="l" state="m"/>
    <connection from="n2_5_to_n3_5" to="n3_5_to_n2_5" fromLane="0" toLane="0" via=":n3_5_11_0" dir="t" state="m"/>
    <connection from="n2_6_to_n1_6" to="n1_6_to_n0_6" fromLane="0" toLane="0" via=":n1_6_0_0" dir="s" state="M"/>
    <connection from="n2_6_to_n1_6" to="n1_6_to_n2_6" fromLane="0" toLane="0" via=":n1_6_1_0" dir="t" state="m"/>
    <connection from="n2_6_to_n2_5" to="n2_5_to_n3_5" fromLane="0" toLane="0" via=":n2_5_4_0" dir="r" state="m"/>
    <connection from="n2_6_to_n2_5" to="n2_5_to_n2_4" fromLane="0" toLane="0" via=":n2_5_5_0" dir="s" state="m"/>
    <connection from="n2_6_to_n2_5" to="n2_5_to_n1_5" fromLane="0" toLane="0" via=":n2_5_6_0" dir="l" state="m"/>
    <connection from="n2_6_to_n2_5" to="n2_5_to_n2_6" fromLane="0" toLane="0" via=":n2_5_7_0" dir="t" state="m"/>
    <connection from="n2_6_to_n3_6" to="n3_6_to_n4_6" fromLane="0" toLane="0" via=":n3_6_3_0" dir="s" state="M"/>
    <connection from="n2_6_to_n3_6" to="n3_6_to_n3_5" fromLane="0" toLane="0" via=":n3_6_4_0" dir="l" state="m"/>
    <connection from="n2_6_to_n3_6" to="n3_6_to_n2_6" fromLane="0" toLane="0" via=":n3_6_5_0" dir="t" state="m"/>
    <connection from="n3_0_to_n2_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" via=":n2_0_0_0" dir="s" state="M"/>
    <connection from="n3_0_to_n2_0" to="n2_0_to_n2_1" fromLane="0" toLane="0" via=":n2_0_1_0" dir="l" state="m"/>
    <connection from="n3_0_to_n2_0" to="n2_0_to_n3_0" fromLane="0" toLane="0" via=":n2_0_2_0" dir="t" state="m"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_12_0" dir="r" state="m"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_13_0" dir="s" state="m"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_14_0" dir="l" state="m"/>
    <connection from="n3_0_to_n3_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_15_0" dir="t" state="m"/>
    <connection from="n3_0_to_n4_0" to="n4_0_to_n5_0" fromLane="0" toLane="0" via=":n4_0_4_0" dir="s" state="M"/>
    <connection from="n3_0_to_n4_0" to="n4_0_to_n3_0" fromLane="0" toLane="0" via=":n4_0_5_0" dir="t" state="m"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_0_0" dir="r" state="M"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_1_0" dir="s" state="M"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_2_0" dir="l" state="m"/>
    <connection from="n3_1_to_n2_1" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_3_0" dir="t" state="m"/>
    <connection from="n3_1_to_n3_0" to="n3_0_to_n4_0" fromLane="0" toLane="0" via=":n3_0_3_0" dir="r" state="m"/>
    <connection from="n3_1_to_n3_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" via=":n3_0_4_0" dir="l" state="m"/>
    <connection from="n3_1_to_n3_0" to="n3_0_to_n3_1" fromLane="0" toLane="0" via=":n3_0_5_0" dir="t" state="m"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_12_0" dir="r" state="m"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_13_0" dir="s" state="m"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_14_0" dir="l" state="m"/>
    <connection from="n3_1_to_n3_2" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_15_0" dir="t" state="m"/>
    <connection from="n3_1_to_n4_1" to="n4_1_to_n5_1" fromLane="0" toLane="0" via=":n4_1_6_0" dir="s" state="M"/>
    <connection from="n3_1_to_n4_1" to="n4_1_to_n4_0" fromLane="0" toLane="0" via=":n4_1_7_0" dir="l" state="m"/>
    <connection from="n3_1_to_n4_1" to="n4_1_to_n3_1" fromLane="0" toLane="0" via=":n4_1_8_0" dir="t" state="m"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_0_0" dir="r" state="M"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_1_0" dir="s" state="M"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_2_0" dir="l" state="m"/>
    <connection from="n3_2_to_n2_2" to="n2_2_to_n3_2" fromLane="0" toLane="0" via=":n2_2_3_0" dir="t" state="m"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_4_0" dir="r" state="m"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_5_0" dir="s" state="m"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_6_0" dir="l" state="m"/>
    <connection from="n3_2_to_n3_1" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_7_0" dir="t" state="m"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n3_4" fromLane="0" toLane="0" via=":n3_3_6_0" dir="s" state="M"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n4_3" fromLane="0" toLane="0" via=":n3_3_7_0" dir="l" state="m"/>
    <connection from="n3_2_to_n3_3" to="n3_3_to_n3_2" fromLane="0" toLane="0" via=":n3_3_8_0" dir="t" state="m"/>
    <connection from="n3_2_to_n4_2" to="n4_2_to_n5_2" fromLane="0" toLane="0" via=":n4_2_6_0" dir="s" state="M"/>
    <connection from="n3_2_to_n4_2" to="n4_2_to_n4_1" fromLane="0" toLane="0" via=":n4_2_7_0" dir="l" state="m"/>
    <connection from="n3_2_to_n4_2" to="n4_2_to_n3_2" fromLane="0" toLane="0" via=":n4_2_8_0" dir="t" state="m"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_4_0" dir="r" state="m"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_5_0" dir="s" state="m"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_6_0" dir="l" state="m"/>
    <connection from="n3_3_to_n3_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_7_0" dir="t" state="m"/>
    <connection from="n3_3_to_n3_4" to="n3_4_to_n2_4" fromLane="0" toLane="0" via=":n3_4_12_0" dir="r" state="m"/>
    <connection from="n3_3_to_n3_4" to="n3_4_to_n3_5" fromLane="0" toLane="0" via=":n3_4_13_0" dir="s" state="m"/>
    <connection from="n3_3_to_n3_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_14_0" dir="l" state="m"/>
    <connection from="n3_3_to_n3_4" to="n3_4_to_n3_3" fromLane="0" toLane="0" via=":n3_4_15_0" dir="t" state="m"/>
    <connection from="n3_3_to_n4_3" to="n4_3_to_n5_3" fromLane="0" toLane="0" via=":n4_3_2_0" dir="s" state="m"/>
    <connection from="n3_3_to_n4_3" to="n4_3_to_n4_2" fromLane="0" toLane="0" via=":n4_3_3_0" dir="l" state="m"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n2_3" fromLane="0" toLane="0" via=":n2_4_0_0" dir="r" state="M"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n1_4" fromLane="0" toLane="0" via=":n2_4_1_0" dir="s" state="M"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n2_5" fromLane="0" toLane="0" via=":n2_4_2_0" dir="l" state="m"/>
    <connection from="n3_4_to_n2_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_3_0" dir="t" state="m"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n4_3" fromLane="0" toLane="0" via=":n3_3_0_0" dir="r" state="M"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n3_2" fromLane="0" toLane="0" via=":n3_3_1_0" dir="s" state="M"/>
    <connection from="n3_4_to_n3_3" to="n3_3_to_n3_4" fromLane="0" toLane="0" via=":n3_3_2_0" dir="t" state="m"/>
    <connection from="n3_4_to_n3_5" to="n3_5_to_n2_5" fromLane="0" toLane="0" via=":n3_5_12_0" dir="r" state="m"/>
    <connection from="n3_4_to_n3_5" to="n3_5_to_n3_6" fromLane="0" toLane="0" via=":n3_5_13_0" dir="s" state="m"/>
    <connection from="n3_4_to_n3_5" to="n3_5_to_n4_5" fromLane="0" toLane="0" via=":n3_5_14_0" dir="l" state="m"/>
    <connection from="n3_4_to_n3_5" to="n3_5_to_n3_4" fromLane="0" toLane="0" via=":n3_5_15_0" dir="t" state="m"/>
    <connection from="n3_4_to_n4_4" to="n4_4_to_n5_4" fromLane="0" toLane="0" via=":n4_4_6_0" dir="s" state="M"/>
    <connection from="n3_4_to_n4_4" to="n4_4_to_n4_3" fromLane="0" toLane="0" via=":n4_4_7_0" dir="l" state="m"/>
    <connection from="n3_4_to_n4_4" to="n4_4_to_n3_4" fromLane="0" toLane="0" via=":n4_4_8_0" dir="t" state="m"/>
    <connection from="n3_5_to_n2_5" to="n2_5_to_n2_4" fromLane="0" toLane="0" via=":n2_5_0_0" dir="r" state="M"/>
    <connection from="n3_5_to_n2_5" to="n2_5_to_n1_5" fromLane="0" toLane="0" via=":n2_5_1_0" dir="s" state="M"/>
    <connection from="n3_5_to_n2_5" to="n2_5_to_n2_6" fromLane="0" toLane="0" via=":n2_5_2_0" dir="l" state="m"/>
    <connection from="n3_5_to_n2_5" to="n2_5_to_n3_5" fromLane="0" toLane="0" via=":n2_5_3_0" dir="t" state="m"/>
    <connection from="n3_5_to_n3_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_4_0" dir="r" state="m"/>
    <connection from="n3_5_to_n3_4" to="n3_4_to_n3_3" fromLane="0" toLane="0" via=":n3_4_5_0" dir="s" state="m"/>
    <connection from="n3_5_to_n3_4" to="n3_4_to_n2_4" fromLane="0" toLane="0" via=":n3_4_6_0" dir="l" state="m"/>
    <connection from="n3_5_to_n3_4" to="n3_4_to_n3_5" fromLane="0" toLane="0" via=":n3_4_7_0" dir="t" state="m"/>
    <connection from="n3_5_to_n3_6" to="n3_6_to_n2_6" fromLane="0" toLane="0" via=":n3_6_6_0" dir="r" state="m"/>
    <connection from="n3_5_to_n3_6" to="n3_6_to_n4_6" fromLane="0" toLane="0" via=":n3_6_7_0" dir="l" state="m"/>
    <connection from="n3_5_to_n3_6" to="n3_6_to_n3_5" fromLane="0" toLane="0" via=":n3_6_8_0" dir="t" state="m"/>
    <connection from="n3_5_to_n4_5" to="n4_5_to_n5_5" fromLane="0" toLane="0" via=":n4_5_6_0" dir="s" state="M"/>
    <connection from="n3_5_to_n4_5" to="n4_5_to_n4_4" fromLane="0" toLane="0" via=":n4_5_7_0" dir="l" state="m"/>
    <connection from="n3_5_to_n4_5" to="n4_5_to_n3_5" fromLane="0" toLane="0" via=":n4_5_8_0" dir="t" state="m"/>
    <connection from="n3_6_to_n2_6" to="n2_6_to_n2_5" fromLane="0" toLane="0" via=":n2_6_0_0" dir="r" state="M"/>
    <connection from="n3_6_to_n2_6" to="n2_6_to_n1_6" fromLane="0" toLane="0" via=":n2_6_1_0" dir="s" state="M"/>
    <connection from="n3_6_to_n2_6" to="n2_6_to_n3_6" fromLane="0" toLane="0" via=":n2_6_2_0" dir="t" state="m"/>
    <connection from="n3_6_to_n3_5" to="n3_5_to_n4_5" fromLane="0" toLane="0" via=":n3_5_4_0" dir="r" state="m"/>
    <connection from="n3_6_to_n3_5" to="n3_5_to_n3_4" fromLane="0" toLane="0" via=":n3_5_5_0" dir="s" state="m"/>
    <connection from="n3_6_to_n3_5" to="n3_5_to_n2_5" fromLane="0" toLane="0" via=":n3_5_6_0" dir="l" state="m"/>
    <connection from="n3_6_to_n3_5" to="n3_5_to_n3_6" fromLane="0" toLane="0" via=":n3_5_7_0" dir="t" state="m"/>
    <connection from="n3_6_to_n4_6" to="n4_6_to_n5_6" fromLane="0" toLane="0" via=":n4_6_3_0" dir="s" state="M"/>
    <connection from="n3_6_to_n4_6" to="n4_6_to_n4_5" fromLane="0" toLane="0" via=":n4_6_4_0" dir="l" state="m"/>
    <connection from="n3_6_to_n4_6" to="n4_6_to_n3_6" fromLane="0" toLane="0" via=":n4_6_5_0" dir="t" state="m"/>
    <connection from="n4_0_to_n3_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" via=":n3_0_0_0" dir="s" state="M"/>
    <connection from="n4_0_to_n3_0" to="n3_0_to_n3_1" fromLane="0" toLane="0" via=":n3_0_1_0" dir="l" state="m"/>
    <connection from="n4_0_to_n3_0" to="n3_0_to_n4_0" fromLane="0" toLane="0" via=":n3_0_2_0" dir="t" state="m"/>
    <connection from="n4_0_to_n5_0" to="n5_0_to_n5_1" fromLane="0" toLane="0" via=":n5_0_1_0" dir="r" state="M"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_0_0" dir="r" state="M"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_1_0" dir="s" state="M"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_2_0" dir="l" state="m"/>
    <connection from="n4_1_to_n3_1" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_3_0" dir="t" state="m"/>
    <connection from="n4_1_to_n4_0" to="n4_0_to_n5_0" fromLane="0" toLane="0" via=":n4_0_2_0" dir="r" state="m"/>
    <connection from="n4_1_to_n4_0" to="n4_0_to_n3_0" fromLane="0" toLane="0" via=":n4_0_3_0" dir="l" state="m"/>
    <connection from="n4_1_to_n5_1" to="n5_1_to_n5_2" fromLane="0" toLane="0" via=":n5_1_3_0" dir="r" state="m"/>
    <connection from="n4_1_to_n5_1" to="n5_1_to_n5_0" fromLane="0" toLane="0" via=":n5_1_4_0" dir="l" state="m"/>
    <connection from="n4_1_to_n5_1" to="n5_1_to_n4_1" fromLane="0" toLane="0" via=":n5_1_5_0" dir="t" state="m"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_0_0" dir="r" state="M"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_1_0" dir="s" state="M"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_2_0" dir="l" state="m"/>
    <connection from="n4_2_to_n3_2" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_3_0" dir="t" state="m"/>
    <connection from="n4_2_to_n4_1" to="n4_1_to_n5_1" fromLane="0" toLane="0" via=":n4_1_3_0" dir="r" state="m"/>
    <connection from="n4_2_to_n4_1" to="n4_1_to_n4_0" fromLane="0" toLane="0" via=":n4_1_4_0" dir="s" state="m"/>
    <connection from="n4_2_to_n4_1" to="n4_1_to_n3_1" fromLane="0" toLane="0" via=":n4_1_5_0" dir="l" state="m"/>
    <connection from="n4_2_to_n5_2" to="n5_2_to_n5_3" fromLane="0" toLane="0" via=":n5_2_3_0" dir="r" state="m"/>
    <connection from="n4_2_to_n5_2" to="n5_2_to_n5_1" fromLane="0" toLane="0" via=":n5_2_4_0" dir="l" state="m"/>
    <connection from="n4_2_to_n5_2" to="n5_2_to_n4_2" fromLane="0" toLane="0" via=":n5_2_5_0" dir="t" state="m"/>
    <connection from="n4_3_to_n4_2" to="n4_2_to_n5_2" fromLane="0" toLane="0" via=":n4_2_3_0" dir="r" state="m"/>
    <connection from="n4_3_to_n4_2" to="n4_2_to_n4_1" fromLane="0" toLane="0" via=":n4_2_4_0" dir="s" state="m"/>
    <connection from="n4_3_to_n4_2" to="n4_2_to_n3_2" fromLane="0" toLane="0" via=":n4_2_5_0" dir="l" state="m"/>
    <connection from="n4_3_to_n5_3" to="n5_3_to_n5_4" fromLane="0" toLane="0" via=":n5_3_2_0" dir="r" state="m"/>
    <connection from="n4_3_to_n5_3" to="n5_3_to_n5_2" fromLane="0" toLane="0" via=":n5_3_3_0" dir="l" state="m"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n3_3" fromLane="0" toLane="0" via=":n3_4_0_0" dir="r" state="M"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n2_4" fromLane="0" toLane="0" via=":n3_4_1_0" dir="s" state="M"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n3_5" fromLane="0" toLane="0" via=":n3_4_2_0" dir="l" state="m"/>
    <connection from="n4_4_to_n3_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_3_0" dir="t" state="m"/>
    <connection from="n4_4_to_n4_3" to="n4_3_to_n5_3" fromLane="0" toLane="0" via=":n4_3_0_0" dir="r" state="M"/>
    <connection from="n4_4_to_n4_3" to="n4_3_to_n4_2" fromLane="0" toLane="0" via=":n4_3_1_0" dir="s" state="M"/>
    <connection from="n4_4_to_n5_4" to="n5_4_to_n5_5" fromLane="0" toLane="0" via=":n5_4_3_0" dir="r" state="m"/>
    <connection from="n4_4_to_n5_4" to="n5_4_to_n5_3" fromLane="0" toLane="0" via=":n5_4_4_0" dir="l" state="m"/>
    <connection from="n4_4_to_n5_4" to="n5_4_to_n4_4" fromLane="0" toLane="0" via=":n5_4_5_0" dir="t" state="m"/>
    <connection from="n4_5_to_n3_5" to="n3_5_to_n3_4" fromLane="0" toLane="0" via=":n3_5_0_0" dir="r" state="M"/>
    <connection from="n4_5_to_n3_5" to="n3_5_to_n2_5" fromLane="0" toLane="0" via=":n3_5_1_0" dir="s" state="M"/>
    <connection from="n4_5_to_n3_5" to="n3_5_to_n3_6" fromLane="0" toLane="0" via=":n3_5_2_0" dir="l" state="m"/>
    <connection from="n4_5_to_n3_5" to="n3_5_to_n4_5" fromLane="0" toLane="0" via=":n3_5_3_0" dir="t" state="m"/>
    <connection from="n4_5_to_n4_4" to="n4_4_to_n5_4" fromLane="0" toLane="0" via=":n4_4_3_0" dir="r" state="m"/>
    <connection from="n4_5_to_n4_4" to="n4_4_to_n4_3" fromLane="0" toLane="0" via=":n4_4_4_0" dir="s" state="m"/>
    <connection from="n4_5_to_n4_4" to="n4_4_to_n3_4" fromLane="0" toLane="0" via=":n4_4_5_0" dir="l" state="m"/>
    <connection from="n4_5_to_n5_5" to="n5_5_to_n5_6" fromLane="0" toLane="0" via=":n5_5_3_0" dir="r" state="m"/>
    <connection from="n4_5_to_n5_5" to="n5_5_to_n5_4" fromLane="0" toLane="0" via=":n5_5_4_0" dir="l" state="m"/>
    <connection from="n4_5_to_n5_5" to="n5_5_to_n4_5" fromLane="0" toLane="0" via=":n5_5_5_0" dir="t" state="m"/>
    <connection from="n4_6_to_n3_6" to="n3_6_to_n3_5" fromLane="0" toLane="0" via=":n3_6_0_0" dir="r" state="M"/>
    <connection from="n4_6_to_n3_6" to="n3_6_to_n2_6" fromLane="0" toLane="0" via=":n3_6_1_0" dir="s" state="M"/>
    <connection from="n4_6_to_n3_6" to="n3_6_to_n4_6" fromLane="0" toLane="0" via=":n3_6_2_0" dir="t" state="m"/>
    <connection from="n4_6_to_n4_5" to="n4_5_to_n5_5" fromLane="0" toLane="0" via=":n4_5_3_0" dir="r" state="m"/>
    <connection from="n4_6_to_n4_5" to="n4_5_to_n4_4" fromLane="0" toLane="0" via=":n4_5_4_0" dir="s" state="m"/>
    <connection from="n4_6_to_n4_5" to="n4_5_to_n3_5" fromLane="0" toLane="0" via=":n4_5_5_0" dir="l" state="m"/>
    <connection from="n4_6_to_n5_6" to="n5_6_to_n5_5" fromLane="0" toLane="0" via=":n5_6_0_0" dir="l" state="M"/>
    <connection from="n5_0_to_n4_0" to="n4_0_to_n3_0" fromLane="0" toLane="0" via=":n4_0_0_0" dir="s" state="M"/>
    <connection from="n5_0_to_n4_0" to="n4_0_to_n5_0" fromLane="0" toLane="0" via=":n4_0_1_0" dir="t" state="m"/>
    <connection from="n5_0_to_n5_1" to="n5_1_to_n4_1" fromLane="0" toLane="0" via=":n5_1_6_0" dir="r" state="M"/>
    <connection from="n5_0_to_n5_1" to="n5_1_to_n5_2" fromLane="0" toLane="0" via=":n5_1_7_0" dir="s" state="M"/>
    <connection from="n5_0_to_n5_1" to="n5_1_to_n5_0" fromLane="0" toLane="0" via=":n5_1_8_0" dir="t" state="m"/>
    <connection from="n5_1_to_n4_1" to="n4_1_to_n4_0" fromLane="0" toLane="0" via=":n4_1_0_0" dir="r" state="M"/>
    <connection from="n5_1_to_n4_1" to="n4_1_to_n3_1" fromLane="0" toLane="0" via=":n4_1_1_0" dir="s" state="M"/>
    <connection from="n5_1_to_n4_1" to="n4_1_to_n5_1" fromLane="0" toLane="0" via=":n4_1_2_0" dir="t" state="m"/>
    <connection from="n5_1_to_n5_0" to="n5_0_to_n4_0" fromLane="0" toLane="0" via=":n5_0_0_0" dir="l" state="M"/>
    <connection from="n5_1_to_n5_2" to="n5_2_to_n4_2" fromLane="0" toLane="0" via=":n5_2_6_0" dir="r" state="M"/>
    <connection from="n5_1_to_n5_2" to="n5_2_to_n5_3" fromLane="0" toLane="0" via=":n5_2_7_0" dir="s" state="M"/>
    <connection from="n5_1_to_n5_2" to="n5_2_to_n5_1" fromLane="0" toLane="0" via=":n5_2_8_0" dir="t" state="m"/>
    <connection from="n5_2_to_n4_2" to="n4_2_to_n4_1" fromLane="0" toLane="0" via=":n4_2_0_0" dir="r" state="M"/>
    <connection from="n5_2_to_n4_2" to="n4_2_to_n3_2" fromLane="0" toLane="0" via=":n4_2_1_0" dir="s" state="M"/>
    <connection from="n5_2_to_n4_2" to="n4_2_to_n5_2" fromLane="0" toLane="0" via=":n4_2_2_0" dir="t" state="m"/>
    <connection from="n5_2_to_n5_1" to="n5_1_to_n5_0" fromLane="0" toLane="0" via=":n5_1_0_0" dir="s" state="M"/>
    <connection from="n5_2_to_n5_1" to="n5_1_to_n4_1" fromLane="0" toLane="0" via=":n5_1_1_0" dir="l" state="m"/>
    <connection from="n5_2_to_n5_1" to="n5_1_to_n5_2" fromLane="0" toLane="0" via=":n5_1_2_0" dir="t" state="m"/>
    <connection from="n5_2_to_n5_3" to="n5_3_to_n5_4" fromLane="0" toLane="0" via=":n5_3_4_0" dir="s" state="M"/>
    <connection from="n5_2_to_n5_3" to="n5_3_to_n5_2" fromLane="0" toLane="0" via=":n5_3_5_0" dir="t" state="m"/>
    <connection from="n5_3_to_n5_2" to="n5_2_to_n5_1" fromLane="0" toLane="0" via=":n5_2_0_0" dir="s" state="M"/>
    <connection from="n5_3_to_n5_2" to="n5_2_to_n4_2" fromLane="0" toLane="0" via=":n5_2_1_0" dir="l" state="m"/>
    <connection from="n5_3_to_n5_2" to="n5_2_to_n5_3" fromLane="0" toLane="0" via=":n5_2_2_0" dir="t" state="m"/>
    <connection from="n5_3_to_n5_4" to="n5_4_to_n4_4" fromLane="0" toLane="0" via=":n5_4_6_0" dir="r" state="M"/>
    <connection from="n5_3_to_n5_4" to="n5_4_to_n5_5" fromLane="0" toLane="0" via=":n5_4_7_0" dir="s" state="M"/>
    <connection from="n5_3_to_n5_4" to="n5_4_to_n5_3" fromLane="0" toLane="0" via=":n5_4_8_0" dir="t" state="m"/>
    <connection from="n5_4_to_n4_4" to="n4_4_to_n4_3" fromLane="0" toLane="0" via=":n4_4_0_0" dir="r" state="M"/>
    <connection from="n5_4_to_n4_4" to="n4_4_to_n3_4" fromLane="0" toLane="0" via=":n4_4_1_0" dir="s" state="M"/>
    <connection from="n5_4_to_n4_4" to="n4_4_to_n5_4" fromLane="0" toLane="0" via=":n4_4_2_0" dir="t" state="m"/>
    <connection from="n5_4_to_n5_3" to="n5_3_to_n5_2" fromLane="0" toLane="0" via=":n5_3_0_0" dir="s" state="M"/>
    <connection from="n5_4_to_n5_3" to="n5_3_to_n5_4" fromLane="0" toLane="0" via=":n5_3_1_0" dir="t" state="m"/>
    <connection from="n5_4_to_n5_5" to="n5_5_to_n4_5" fromLane="0" toLane="0" via=":n5_5_6_0" dir="r" state="M"/>
    <connection from="n5_4_to_n5_5" to="n5_5_to_n5_6" fromLane="0" toLane="0" via=":n5_5_7_0" dir="s" state="M"/>
    <connection from="n5_4_to_n5_5" to="n5_5_to_n5_4" fromLane="0" toLane="0" via=":n5_5_8_0" dir="t" state="m"/>
    <connection from="n5_5_to_n4_5" to="n4_5_to_n4_4" fromLane="0" toLane="0" via=":n4_5_0_0" dir="r" state="M"/>
    <connection from="n5_5_to_n4_5" to="n4_5_to_n3_5" fromLane="0" toLane="0" via=":n4_5_1_0" dir="s" state="M"/>
    <connection from="n5_5_to_n4_5" to="n4_5_to_n5_5" fromLane="0" toLane="0" via=":n4_5_2_0" dir="t" state="m"/>
    <connection from="n5_5_to_n5_4" to="n5_4_to_n5_3" fromLane="0" toLane="0" via=":n5_4_0_0" dir="s" state="M"/>
    <connection from="n5_5_to_n5_4" to="n5_4_to_n4_4" fromLane="0" toLane="0" via=":n5_4_1_0" dir="l" state="m"/>
    <connection from="n5_5_to_n5_4" to="n5_4_to_n5_5" fromLane="0" toLane="0" via=":n5_4_2_0" dir="t" state="m"/>
    <connection from="n5_5_to_n5_6" to="n5_6_to_n4_6" fromLane="0" toLane="0" via=":n5_6_1_0" dir="r" state="M"/>
    <connection from="n5_6_to_n4_6" to="n4_6_to_n4_5" fromLane="0" toLane="0" via=":n4_6_0_0" dir="r" state="M"/>
    <connection from="n5_6_to_n4_6" to="n4_6_to_n3_6" fromLane="0" toLane="0" via=":n4_6_1_0" dir="s" state="M"/>
    <connection from="n5_6_to_n4_6" to="n4_6_to_n5_6" fromLane="0" toLane="0" via=":n4_6_2_0" dir="t" state="m"/>
    <connection from="n5_6_to_n5_5" to="n5_5_to_n5_4" fromLane="0" toLane="0" via=":n5_5_0_0" dir="s" state="M"/>
    <connection from="n5_6_to_n5_5" to="n5_5_to_n4_5" fromLane="0" toLane="0" via=":n5_5_1_0" dir="l" state="m"/>
    <connection from="n5_6_to_n5_5" to="n5_5_to_n5_6" fromLane="0" toLane="0" via=":n5_5_2_0" dir="t" state="m"/>

    <connection from=":n0_0_0" to="n0_0_to_n0_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_0_1" to="n0_0_to_n1_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_0" to="n0_1_to_n0_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_1" to="n0_1_to_n0_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_1_2" to="n0_1_to_n1_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_1_3" to="n0_1_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_1_4" to="n0_1_to_n0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1_5" to="n0_1_to_n0_2" fromLane="0" toLane="0" via=":n0_1_9_0" dir="t" state="m"/>
    <connection from=":n0_1_9" to="n0_1_to_n0_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_1_6" to="n0_1_to_n0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_1_7" to="n0_1_to_n1_1" fromLane="0" toLane="0" via=":n0_1_10_0" dir="l" state="m"/>
    <connection from=":n0_1_10" to="n0_1_to_n1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_1_8" to="n0_1_to_n0_0" fromLane="0" toLane="0" via=":n0_1_11_0" dir="t" state="m"/>
    <connection from=":n0_1_11" to="n0_1_to_n0_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_2_0" to="n0_2_to_n0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_2_1" to="n0_2_to_n0_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_2_2" to="n0_2_to_n1_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_2_3" to="n0_2_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_2_4" to="n0_2_to_n0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2_5" to="n0_2_to_n0_3" fromLane="0" toLane="0" via=":n0_2_9_0" dir="t" state="m"/>
    <connection from=":n0_2_9" to="n0_2_to_n0_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_2_6" to="n0_2_to_n0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_2_7" to="n0_2_to_n1_2" fromLane="0" toLane="0" via=":n0_2_10_0" dir="l" state="m"/>
    <connection from=":n0_2_10" to="n0_2_to_n1_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_2_8" to="n0_2_to_n0_1" fromLane="0" toLane="0" via=":n0_2_11_0" dir="t" state="m"/>
    <connection from=":n0_2_11" to="n0_2_to_n0_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_3_0" to="n0_3_to_n1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_3_1" to="n0_3_to_n0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_3_2" to="n0_3_to_n0_4" fromLane="0" toLane="0" via=":n0_3_6_0" dir="t" state="m"/>
    <connection from=":n0_3_6" to="n0_3_to_n0_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_3_3" to="n0_3_to_n0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_3_4" to="n0_3_to_n1_3" fromLane="0" toLane="0" via=":n0_3_7_0" dir="l" state="m"/>
    <connection from=":n0_3_7" to="n0_3_to_n1_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_3_5" to="n0_3_to_n0_2" fromLane="0" toLane="0" via=":n0_3_8_0" dir="t" state="m"/>
    <connection from=":n0_3_8" to="n0_3_to_n0_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_4_0" to="n0_4_to_n0_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_4_1" to="n0_4_to_n0_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_4_2" to="n0_4_to_n1_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_4_3" to="n0_4_to_n1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_4_4" to="n0_4_to_n0_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_4_5" to="n0_4_to_n0_5" fromLane="0" toLane="0" via=":n0_4_9_0" dir="t" state="m"/>
    <connection from=":n0_4_9" to="n0_4_to_n0_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_4_6" to="n0_4_to_n0_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_4_7" to="n0_4_to_n1_4" fromLane="0" toLane="0" via=":n0_4_10_0" dir="l" state="m"/>
    <connection from=":n0_4_10" to="n0_4_to_n1_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_4_8" to="n0_4_to_n0_3" fromLane="0" toLane="0" via=":n0_4_11_0" dir="t" state="m"/>
    <connection from=":n0_4_11" to="n0_4_to_n0_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_5_0" to="n0_5_to_n0_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_5_1" to="n0_5_to_n0_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_5_2" to="n0_5_to_n1_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_5_3" to="n0_5_to_n1_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_5_4" to="n0_5_to_n0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_5_5" to="n0_5_to_n0_6" fromLane="0" toLane="0" via=":n0_5_9_0" dir="t" state="m"/>
    <connection from=":n0_5_9" to="n0_5_to_n0_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_5_6" to="n0_5_to_n0_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_5_7" to="n0_5_to_n1_5" fromLane="0" toLane="0" via=":n0_5_10_0" dir="l" state="m"/>
    <connection from=":n0_5_10" to="n0_5_to_n1_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n0_5_8" to="n0_5_to_n0_4" fromLane="0" toLane="0" via=":n0_5_11_0" dir="t" state="m"/>
    <connection from=":n0_5_11" to="n0_5_to_n0_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n0_6_0" to="n0_6_to_n0_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n0_6_1" to="n0_6_to_n1_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_0_0" to="n1_0_to_n0_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0_1" to="n1_0_to_n1_1" fromLane="0" toLane="0" via=":n1_0_6_0" dir="l" state="m"/>
    <connection from=":n1_0_6" to="n1_0_to_n1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_0_2" to="n1_0_to_n2_0" fromLane="0" toLane="0" via=":n1_0_7_0" dir="t" state="m"/>
    <connection from=":n1_0_7" to="n1_0_to_n2_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_0_3" to="n1_0_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_0_4" to="n1_0_to_n2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0_5" to="n1_0_to_n0_0" fromLane="0" toLane="0" via=":n1_0_8_0" dir="t" state="m"/>
    <connection from=":n1_0_8" to="n1_0_to_n0_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_1_0" to="n1_1_to_n0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_1" to="n1_1_to_n1_2" fromLane="0" toLane="0" via=":n1_1_9_0" dir="l" state="m"/>
    <connection from=":n1_1_9" to="n1_1_to_n1_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_1_2" to="n1_1_to_n2_1" fromLane="0" toLane="0" via=":n1_1_10_0" dir="t" state="m"/>
    <connection from=":n1_1_10" to="n1_1_to_n2_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_1_3" to="n1_1_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_4" to="n1_1_to_n2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_5" to="n1_1_to_n0_1" fromLane="0" toLane="0" via=":n1_1_11_0" dir="t" state="m"/>
    <connection from=":n1_1_11" to="n1_1_to_n0_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_1_6" to="n1_1_to_n0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_1_7" to="n1_1_to_n1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1_8" to="n1_1_to_n2_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2_0" to="n1_2_to_n0_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_1" to="n1_2_to_n1_3" fromLane="0" toLane="0" via=":n1_2_9_0" dir="l" state="m"/>
    <connection from=":n1_2_9" to="n1_2_to_n1_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2_2" to="n1_2_to_n2_2" fromLane="0" toLane="0" via=":n1_2_10_0" dir="t" state="m"/>
    <connection from=":n1_2_10" to="n1_2_to_n2_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_2_3" to="n1_2_to_n1_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_4" to="n1_2_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_5" to="n1_2_to_n0_2" fromLane="0" toLane="0" via=":n1_2_11_0" dir="t" state="m"/>
    <connection from=":n1_2_11" to="n1_2_to_n0_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_2_6" to="n1_2_to_n0_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_2_7" to="n1_2_to_n1_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_2_8" to="n1_2_to_n2_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_3_0" to="n1_3_to_n1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_3_1" to="n1_3_to_n2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_2" to="n1_3_to_n1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_3_3" to="n1_3_to_n2_3" fromLane="0" toLane="0" via=":n1_3_4_0" dir="l" state="m"/>
    <connection from=":n1_3_4" to="n1_3_to_n2_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_4_0" to="n1_4_to_n0_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_1" to="n1_4_to_n1_5" fromLane="0" toLane="0" via=":n1_4_9_0" dir="l" state="m"/>
    <connection from=":n1_4_9" to="n1_4_to_n1_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_4_2" to="n1_4_to_n2_4" fromLane="0" toLane="0" via=":n1_4_10_0" dir="t" state="m"/>
    <connection from=":n1_4_10" to="n1_4_to_n2_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_4_3" to="n1_4_to_n1_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4_4" to="n1_4_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_5" to="n1_4_to_n0_4" fromLane="0" toLane="0" via=":n1_4_11_0" dir="t" state="m"/>
    <connection from=":n1_4_11" to="n1_4_to_n0_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_4_6" to="n1_4_to_n0_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_4_7" to="n1_4_to_n1_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_4_8" to="n1_4_to_n2_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_5_0" to="n1_5_to_n0_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_5_1" to="n1_5_to_n1_6" fromLane="0" toLane="0" via=":n1_5_9_0" dir="l" state="m"/>
    <connection from=":n1_5_9" to="n1_5_to_n1_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_5_2" to="n1_5_to_n2_5" fromLane="0" toLane="0" via=":n1_5_10_0" dir="t" state="m"/>
    <connection from=":n1_5_10" to="n1_5_to_n2_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_5_3" to="n1_5_to_n1_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_5_4" to="n1_5_to_n2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_5_5" to="n1_5_to_n0_5" fromLane="0" toLane="0" via=":n1_5_11_0" dir="t" state="m"/>
    <connection from=":n1_5_11" to="n1_5_to_n0_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_5_6" to="n1_5_to_n0_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_5_7" to="n1_5_to_n1_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_5_8" to="n1_5_to_n2_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_6_0" to="n1_6_to_n0_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_6_1" to="n1_6_to_n2_6" fromLane="0" toLane="0" via=":n1_6_6_0" dir="t" state="m"/>
    <connection from=":n1_6_6" to="n1_6_to_n2_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_6_2" to="n1_6_to_n2_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_6_3" to="n1_6_to_n0_6" fromLane="0" toLane="0" via=":n1_6_7_0" dir="t" state="m"/>
    <connection from=":n1_6_7" to="n1_6_to_n0_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n1_6_4" to="n1_6_to_n0_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_6_5" to="n1_6_to_n2_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0_0" to="n2_0_to_n1_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0_1" to="n2_0_to_n2_1" fromLane="0" toLane="0" via=":n2_0_9_0" dir="l" state="m"/>
    <connection from=":n2_0_9" to="n2_0_to_n2_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0_2" to="n2_0_to_n3_0" fromLane="0" toLane="0" via=":n2_0_10_0" dir="t" state="m"/>
    <connection from=":n2_0_10" to="n2_0_to_n3_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_0_3" to="n2_0_to_n3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_0_4" to="n2_0_to_n1_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_0_5" to="n2_0_to_n2_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_0_6" to="n2_0_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_0_7" to="n2_0_to_n3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0_8" to="n2_0_to_n1_0" fromLane="0" toLane="0" via=":n2_0_11_0" dir="t" state="m"/>
    <connection from=":n2_0_11" to="n2_0_to_n1_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_1_0" to="n2_1_to_n2_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_1" to="n2_1_to_n1_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_2" to="n2_1_to_n2_2" fromLane="0" toLane="0" via=":n2_1_16_0" dir="l" state="m"/>
    <connection from=":n2_1_16" to="n2_1_to_n2_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1_3" to="n2_1_to_n3_1" fromLane="0" toLane="0" via=":n2_1_17_0" dir="t" state="m"/>
    <connection from=":n2_1_17" to="n2_1_to_n3_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_1_4" to="n2_1_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_5" to="n2_1_to_n2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_6" to="n2_1_to_n1_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1_7" to="n2_1_to_n2_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_1_8" to="n2_1_to_n2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_9" to="n2_1_to_n3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_10" to="n2_1_to_n2_0" fromLane="0" toLane="0" via=":n2_1_18_0" dir="l" state="m"/>
    <connection from=":n2_1_18" to="n2_1_to_n2_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1_11" to="n2_1_to_n1_1" fromLane="0" toLane="0" via=":n2_1_19_0" dir="t" state="m"/>
    <connection from=":n2_1_19" to="n2_1_to_n1_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_1_12" to="n2_1_to_n1_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_1_13" to="n2_1_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_1_14" to="n2_1_to_n3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_1_15" to="n2_1_to_n2_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_2_0" to="n2_2_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_1" to="n2_2_to_n1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_2" to="n2_2_to_n2_3" fromLane="0" toLane="0" via=":n2_2_16_0" dir="l" state="m"/>
    <connection from=":n2_2_16" to="n2_2_to_n2_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2_3" to="n2_2_to_n3_2" fromLane="0" toLane="0" via=":n2_2_17_0" dir="t" state="m"/>
    <connection from=":n2_2_17" to="n2_2_to_n3_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_2_4" to="n2_2_to_n3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_5" to="n2_2_to_n2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_6" to="n2_2_to_n1_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2_7" to="n2_2_to_n2_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_2_8" to="n2_2_to_n2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_9" to="n2_2_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_10" to="n2_2_to_n2_1" fromLane="0" toLane="0" via=":n2_2_18_0" dir="l" state="m"/>
    <connection from=":n2_2_18" to="n2_2_to_n2_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2_11" to="n2_2_to_n1_2" fromLane="0" toLane="0" via=":n2_2_19_0" dir="t" state="m"/>
    <connection from=":n2_2_19" to="n2_2_to_n1_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_2_12" to="n2_2_to_n1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_2_13" to="n2_2_to_n2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_2_14" to="n2_2_to_n3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2_15" to="n2_2_to_n2_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_3_0" to="n2_3_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_1" to="n2_3_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_2" to="n2_3_to_n2_4" fromLane="0" toLane="0" via=":n2_3_9_0" dir="t" state="m"/>
    <connection from=":n2_3_9" to="n2_3_to_n2_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_3_3" to="n2_3_to_n2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3_4" to="n2_3_to_n3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_5" to="n2_3_to_n2_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_3_6" to="n2_3_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_3_7" to="n2_3_to_n3_3" fromLane="0" toLane="0" via=":n2_3_10_0" dir="l" state="m"/>
    <connection from=":n2_3_10" to="n2_3_to_n3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_3_8" to="n2_3_to_n2_2" fromLane="0" toLane="0" via=":n2_3_11_0" dir="t" state="m"/>
    <connection from=":n2_3_11" to="n2_3_to_n2_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_4_0" to="n2_4_to_n2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_1" to="n2_4_to_n1_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_2" to="n2_4_to_n2_5" fromLane="0" toLane="0" via=":n2_4_16_0" dir="l" state="m"/>
    <connection from=":n2_4_16" to="n2_4_to_n2_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_4_3" to="n2_4_to_n3_4" fromLane="0" toLane="0" via=":n2_4_17_0" dir="t" state="m"/>
    <connection from=":n2_4_17" to="n2_4_to_n3_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_4_4" to="n2_4_to_n3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_5" to="n2_4_to_n2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_6" to="n2_4_to_n1_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_4_7" to="n2_4_to_n2_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_4_8" to="n2_4_to_n2_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_9" to="n2_4_to_n3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_10" to="n2_4_to_n2_3" fromLane="0" toLane="0" via=":n2_4_18_0" dir="l" state="m"/>
    <connection from=":n2_4_18" to="n2_4_to_n2_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_4_11" to="n2_4_to_n1_4" fromLane="0" toLane="0" via=":n2_4_19_0" dir="t" state="m"/>
    <connection from=":n2_4_19" to="n2_4_to_n1_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_4_12" to="n2_4_to_n1_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_4_13" to="n2_4_to_n2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_4_14" to="n2_4_to_n3_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_4_15" to="n2_4_to_n2_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_5_0" to="n2_5_to_n2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_5_1" to="n2_5_to_n1_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_5_2" to="n2_5_to_n2_6" fromLane="0" toLane="0" via=":n2_5_16_0" dir="l" state="m"/>
    <connection from=":n2_5_16" to="n2_5_to_n2_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_5_3" to="n2_5_to_n3_5" fromLane="0" toLane="0" via=":n2_5_17_0" dir="t" state="m"/>
    <connection from=":n2_5_17" to="n2_5_to_n3_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_5_4" to="n2_5_to_n3_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_5_5" to="n2_5_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_5_6" to="n2_5_to_n1_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_5_7" to="n2_5_to_n2_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_5_8" to="n2_5_to_n2_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_5_9" to="n2_5_to_n3_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_5_10" to="n2_5_to_n2_4" fromLane="0" toLane="0" via=":n2_5_18_0" dir="l" state="m"/>
    <connection from=":n2_5_18" to="n2_5_to_n2_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_5_11" to="n2_5_to_n1_5" fromLane="0" toLane="0" via=":n2_5_19_0" dir="t" state="m"/>
    <connection from=":n2_5_19" to="n2_5_to_n1_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_5_12" to="n2_5_to_n1_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_5_13" to="n2_5_to_n2_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_5_14" to="n2_5_to_n3_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_5_15" to="n2_5_to_n2_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_6_0" to="n2_6_to_n2_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_6_1" to="n2_6_to_n1_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_6_2" to="n2_6_to_n3_6" fromLane="0" toLane="0" via=":n2_6_9_0" dir="t" state="m"/>
    <connection from=":n2_6_9" to="n2_6_to_n3_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_6_3" to="n2_6_to_n3_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_6_4" to="n2_6_to_n2_5" fromLane="0" toLane="0" via=":n2_6_10_0" dir="l" state="m"/>
    <connection from=":n2_6_10" to="n2_6_to_n2_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_6_5" to="n2_6_to_n1_6" fromLane="0" toLane="0" via=":n2_6_11_0" dir="t" state="m"/>
    <connection from=":n2_6_11" to="n2_6_to_n1_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n2_6_6" to="n2_6_to_n1_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_6_7" to="n2_6_to_n3_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_6_8" to="n2_6_to_n2_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0_0" to="n3_0_to_n2_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0_1" to="n3_0_to_n3_1" fromLane="0" toLane="0" via=":n3_0_9_0" dir="l" state="m"/>
    <connection from=":n3_0_9" to="n3_0_to_n3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_0_2" to="n3_0_to_n4_0" fromLane="0" toLane="0" via=":n3_0_10_0" dir="t" state="m"/>
    <connection from=":n3_0_10" to="n3_0_to_n4_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0_3" to="n3_0_to_n4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_0_4" to="n3_0_to_n2_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_0_5" to="n3_0_to_n3_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_0_6" to="n3_0_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_0_7" to="n3_0_to_n4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0_8" to="n3_0_to_n2_0" fromLane="0" toLane="0" via=":n3_0_11_0" dir="t" state="m"/>
    <connection from=":n3_0_11" to="n3_0_to_n2_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_1_0" to="n3_1_to_n3_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_1" to="n3_1_to_n2_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_2" to="n3_1_to_n3_2" fromLane="0" toLane="0" via=":n3_1_16_0" dir="l" state="m"/>
    <connection from=":n3_1_16" to="n3_1_to_n3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_3" to="n3_1_to_n4_1" fromLane="0" toLane="0" via=":n3_1_17_0" dir="t" state="m"/>
    <connection from=":n3_1_17" to="n3_1_to_n4_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_1_4" to="n3_1_to_n4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_5" to="n3_1_to_n3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_6" to="n3_1_to_n2_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_7" to="n3_1_to_n3_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_1_8" to="n3_1_to_n3_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_9" to="n3_1_to_n4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_10" to="n3_1_to_n3_0" fromLane="0" toLane="0" via=":n3_1_18_0" dir="l" state="m"/>
    <connection from=":n3_1_18" to="n3_1_to_n3_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_11" to="n3_1_to_n2_1" fromLane="0" toLane="0" via=":n3_1_19_0" dir="t" state="m"/>
    <connection from=":n3_1_19" to="n3_1_to_n2_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_1_12" to="n3_1_to_n2_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_1_13" to="n3_1_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1_14" to="n3_1_to_n4_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_1_15" to="n3_1_to_n3_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_2_0" to="n3_2_to_n3_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_1" to="n3_2_to_n2_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_2" to="n3_2_to_n3_3" fromLane="0" toLane="0" via=":n3_2_16_0" dir="l" state="m"/>
    <connection from=":n3_2_16" to="n3_2_to_n3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2_3" to="n3_2_to_n4_2" fromLane="0" toLane="0" via=":n3_2_17_0" dir="t" state="m"/>
    <connection from=":n3_2_17" to="n3_2_to_n4_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_2_4" to="n3_2_to_n4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_5" to="n3_2_to_n3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_6" to="n3_2_to_n2_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2_7" to="n3_2_to_n3_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_2_8" to="n3_2_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_9" to="n3_2_to_n4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_10" to="n3_2_to_n3_1" fromLane="0" toLane="0" via=":n3_2_18_0" dir="l" state="m"/>
    <connection from=":n3_2_18" to="n3_2_to_n3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2_11" to="n3_2_to_n2_2" fromLane="0" toLane="0" via=":n3_2_19_0" dir="t" state="m"/>
    <connection from=":n3_2_19" to="n3_2_to_n2_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_2_12" to="n3_2_to_n2_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_2_13" to="n3_2_to_n3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_2_14" to="n3_2_to_n4_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2_15" to="n3_2_to_n3_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_3_0" to="n3_3_to_n4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_1" to="n3_3_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_2" to="n3_3_to_n3_4" fromLane="0" toLane="0" via=":n3_3_9_0" dir="t" state="m"/>
    <connection from=":n3_3_9" to="n3_3_to_n3_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_3_3" to="n3_3_to_n3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3_4" to="n3_3_to_n4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_5" to="n3_3_to_n3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3_6" to="n3_3_to_n3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_3_7" to="n3_3_to_n4_3" fromLane="0" toLane="0" via=":n3_3_10_0" dir="l" state="m"/>
    <connection from=":n3_3_10" to="n3_3_to_n4_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_3_8" to="n3_3_to_n3_2" fromLane="0" toLane="0" via=":n3_3_11_0" dir="t" state="m"/>
    <connection from=":n3_3_11" to="n3_3_to_n3_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_4_0" to="n3_4_to_n3_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_1" to="n3_4_to_n2_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_2" to="n3_4_to_n3_5" fromLane="0" toLane="0" via=":n3_4_16_0" dir="l" state="m"/>
    <connection from=":n3_4_16" to="n3_4_to_n3_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_3" to="n3_4_to_n4_4" fromLane="0" toLane="0" via=":n3_4_17_0" dir="t" state="m"/>
    <connection from=":n3_4_17" to="n3_4_to_n4_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_4_4" to="n3_4_to_n4_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_5" to="n3_4_to_n3_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_6" to="n3_4_to_n2_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_7" to="n3_4_to_n3_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_4_8" to="n3_4_to_n3_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_9" to="n3_4_to_n4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_10" to="n3_4_to_n3_3" fromLane="0" toLane="0" via=":n3_4_18_0" dir="l" state="m"/>
    <connection from=":n3_4_18" to="n3_4_to_n3_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_11" to="n3_4_to_n2_4" fromLane="0" toLane="0" via=":n3_4_19_0" dir="t" state="m"/>
    <connection from=":n3_4_19" to="n3_4_to_n2_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_4_12" to="n3_4_to_n2_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_4_13" to="n3_4_to_n3_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_4_14" to="n3_4_to_n4_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4_15" to="n3_4_to_n3_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_5_0" to="n3_5_to_n3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_5_1" to="n3_5_to_n2_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_5_2" to="n3_5_to_n3_6" fromLane="0" toLane="0" via=":n3_5_16_0" dir="l" state="m"/>
    <connection from=":n3_5_16" to="n3_5_to_n3_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_5_3" to="n3_5_to_n4_5" fromLane="0" toLane="0" via=":n3_5_17_0" dir="t" state="m"/>
    <connection from=":n3_5_17" to="n3_5_to_n4_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_5_4" to="n3_5_to_n4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_5_5" to="n3_5_to_n3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_5_6" to="n3_5_to_n2_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_5_7" to="n3_5_to_n3_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_5_8" to="n3_5_to_n3_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_5_9" to="n3_5_to_n4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_5_10" to="n3_5_to_n3_4" fromLane="0" toLane="0" via=":n3_5_18_0" dir="l" state="m"/>
    <connection from=":n3_5_18" to="n3_5_to_n3_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_5_11" to="n3_5_to_n2_5" fromLane="0" toLane="0" via=":n3_5_19_0" dir="t" state="m"/>
    <connection from=":n3_5_19" to="n3_5_to_n2_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_5_12" to="n3_5_to_n2_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_5_13" to="n3_5_to_n3_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_5_14" to="n3_5_to_n4_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_5_15" to="n3_5_to_n3_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_6_0" to="n3_6_to_n3_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_6_1" to="n3_6_to_n2_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_6_2" to="n3_6_to_n4_6" fromLane="0" toLane="0" via=":n3_6_9_0" dir="t" state="m"/>
    <connection from=":n3_6_9" to="n3_6_to_n4_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_6_3" to="n3_6_to_n4_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_6_4" to="n3_6_to_n3_5" fromLane="0" toLane="0" via=":n3_6_10_0" dir="l" state="m"/>
    <connection from=":n3_6_10" to="n3_6_to_n3_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_6_5" to="n3_6_to_n2_6" fromLane="0" toLane="0" via=":n3_6_11_0" dir="t" state="m"/>
    <connection from=":n3_6_11" to="n3_6_to_n2_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n3_6_6" to="n3_6_to_n2_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_6_7" to="n3_6_to_n4_6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_6_8" to="n3_6_to_n3_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_0_0" to="n4_0_to_n3_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0_1" to="n4_0_to_n5_0" fromLane="0" toLane="0" via=":n4_0_6_0" dir="t" state="m"/>
    <connection from=":n4_0_6" to="n4_0_to_n5_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_0_2" to="n4_0_to_n5_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_0_3" to="n4_0_to_n3_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_0_4" to="n4_0_to_n5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0_5" to="n4_0_to_n3_0" fromLane="0" toLane="0" via=":n4_0_7_0" dir="t" state="m"/>
    <connection from=":n4_0_7" to="n4_0_to_n3_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_1_0" to="n4_1_to_n4_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_1" to="n4_1_to_n3_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1_2" to="n4_1_to_n5_1" fromLane="0" toLane="0" via=":n4_1_9_0" dir="t" state="m"/>
    <connection from=":n4_1_9" to="n4_1_to_n5_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_1_3" to="n4_1_to_n5_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_1_4" to="n4_1_to_n4_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1_5" to="n4_1_to_n3_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_1_6" to="n4_1_to_n5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_1_7" to="n4_1_to_n4_0" fromLane="0" toLane="0" via=":n4_1_10_0" dir="l" state="m"/>
    <connection from=":n4_1_10" to="n4_1_to_n4_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_1_8" to="n4_1_to_n3_1" fromLane="0" toLane="0" via=":n4_1_11_0" dir="t" state="m"/>
    <connection from=":n4_1_11" to="n4_1_to_n3_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_2_0" to="n4_2_to_n4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_2_1" to="n4_2_to_n3_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_2" to="n4_2_to_n5_2" fromLane="0" toLane="0" via=":n4_2_9_0" dir="t" state="m"/>
    <connection from=":n4_2_9" to="n4_2_to_n5_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_2_3" to="n4_2_to_n5_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_2_4" to="n4_2_to_n4_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_5" to="n4_2_to_n3_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_2_6" to="n4_2_to_n5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_2_7" to="n4_2_to_n4_1" fromLane="0" toLane="0" via=":n4_2_10_0" dir="l" state="m"/>
    <connection from=":n4_2_10" to="n4_2_to_n4_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_2_8" to="n4_2_to_n3_2" fromLane="0" toLane="0" via=":n4_2_11_0" dir="t" state="m"/>
    <connection from=":n4_2_11" to="n4_2_to_n3_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_3_0" to="n4_3_to_n5_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_3_1" to="n4_3_to_n4_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3_2" to="n4_3_to_n5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_3_3" to="n4_3_to_n4_2" fromLane="0" toLane="0" via=":n4_3_4_0" dir="l" state="m"/>
    <connection from=":n4_3_4" to="n4_3_to_n4_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_4_0" to="n4_4_to_n4_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_4_1" to="n4_4_to_n3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_4_2" to="n4_4_to_n5_4" fromLane="0" toLane="0" via=":n4_4_9_0" dir="t" state="m"/>
    <connection from=":n4_4_9" to="n4_4_to_n5_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_4_3" to="n4_4_to_n5_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_4_4" to="n4_4_to_n4_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_4_5" to="n4_4_to_n3_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_4_6" to="n4_4_to_n5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_4_7" to="n4_4_to_n4_3" fromLane="0" toLane="0" via=":n4_4_10_0" dir="l" state="m"/>
    <connection from=":n4_4_10" to="n4_4_to_n4_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_4_8" to="n4_4_to_n3_4" fromLane="0" toLane="0" via=":n4_4_11_0" dir="t" state="m"/>
    <connection from=":n4_4_11" to="n4_4_to_n3_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_5_0" to="n4_5_to_n4_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_5_1" to="n4_5_to_n3_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_5_2" to="n4_5_to_n5_5" fromLane="0" toLane="0" via=":n4_5_9_0" dir="t" state="m"/>
    <connection from=":n4_5_9" to="n4_5_to_n5_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_5_3" to="n4_5_to_n5_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_5_4" to="n4_5_to_n4_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_5_5" to="n4_5_to_n3_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_5_6" to="n4_5_to_n5_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_5_7" to="n4_5_to_n4_4" fromLane="0" toLane="0" via=":n4_5_10_0" dir="l" state="m"/>
    <connection from=":n4_5_10" to="n4_5_to_n4_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_5_8" to="n4_5_to_n3_5" fromLane="0" toLane="0" via=":n4_5_11_0" dir="t" state="m"/>
    <connection from=":n4_5_11" to="n4_5_to_n3_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_6_0" to="n4_6_to_n4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n4_6_1" to="n4_6_to_n3_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_6_2" to="n4_6_to_n5_6" fromLane="0" toLane="0" via=":n4_6_6_0" dir="t" state="m"/>
    <connection from=":n4_6_6" to="n4_6_to_n5_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n4_6_3" to="n4_6_to_n5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_6_4" to="n4_6_to_n4_5" fromLane="0" toLane="0" via=":n4_6_7_0" dir="l" state="m"/>
    <connection from=":n4_6_7" to="n4_6_to_n4_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n4_6_5" to="n4_6_to_n3_6" fromLane="0" toLane="0" via=":n4_6_8_0" dir="t" state="m"/>
    <connection from=":n4_6_8" to="n4_6_to_n3_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_0_0" to="n5_0_to_n4_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_0_1" to="n5_0_to_n5_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_1_0" to="n5_1_to_n5_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_1_1" to="n5_1_to_n4_1" fromLane="0" toLane="0" via=":n5_1_9_0" dir="l" state="m"/>
    <connection from=":n5_1_9" to="n5_1_to_n4_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_1_2" to="n5_1_to_n5_2" fromLane="0" toLane="0" via=":n5_1_10_0" dir="t" state="m"/>
    <connection from=":n5_1_10" to="n5_1_to_n5_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_1_3" to="n5_1_to_n5_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_1_4" to="n5_1_to_n5_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_1_5" to="n5_1_to_n4_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_1_6" to="n5_1_to_n4_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_1_7" to="n5_1_to_n5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_1_8" to="n5_1_to_n5_0" fromLane="0" toLane="0" via=":n5_1_11_0" dir="t" state="m"/>
    <connection from=":n5_1_11" to="n5_1_to_n5_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_2_0" to="n5_2_to_n5_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_2_1" to="n5_2_to_n4_2" fromLane="0" toLane="0" via=":n5_2_9_0" dir="l" state="m"/>
    <connection from=":n5_2_9" to="n5_2_to_n4_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_2_2" to="n5_2_to_n5_3" fromLane="0" toLane="0" via=":n5_2_10_0" dir="t" state="m"/>
    <connection from=":n5_2_10" to="n5_2_to_n5_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_2_3" to="n5_2_to_n5_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_2_4" to="n5_2_to_n5_1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_2_5" to="n5_2_to_n4_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_2_6" to="n5_2_to_n4_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_2_7" to="n5_2_to_n5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_2_8" to="n5_2_to_n5_1" fromLane="0" toLane="0" via=":n5_2_11_0" dir="t" state="m"/>
    <connection from=":n5_2_11" to="n5_2_to_n5_1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_3_0" to="n5_3_to_n5_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_3_1" to="n5_3_to_n5_4" fromLane="0" toLane="0" via=":n5_3_6_0" dir="t" state="m"/>
    <connection from=":n5_3_6" to="n5_3_to_n5_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_3_2" to="n5_3_to_n5_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_3_3" to="n5_3_to_n5_2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_3_4" to="n5_3_to_n5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_3_5" to="n5_3_to_n5_2" fromLane="0" toLane="0" via=":n5_3_7_0" dir="t" state="m"/>
    <connection from=":n5_3_7" to="n5_3_to_n5_2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_4_0" to="n5_4_to_n5_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_4_1" to="n5_4_to_n4_4" fromLane="0" toLane="0" via=":n5_4_9_0" dir="l" state="m"/>
    <connection from=":n5_4_9" to="n5_4_to_n4_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_4_2" to="n5_4_to_n5_5" fromLane="0" toLane="0" via=":n5_4_10_0" dir="t" state="m"/>
    <connection from=":n5_4_10" to="n5_4_to_n5_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_4_3" to="n5_4_to_n5_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_4_4" to="n5_4_to_n5_3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_4_5" to="n5_4_to_n4_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_4_6" to="n5_4_to_n4_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_4_7" to="n5_4_to_n5_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_4_8" to="n5_4_to_n5_3" fromLane="0" toLane="0" via=":n5_4_11_0" dir="t" state="m"/>
    <connection from=":n5_4_11" to="n5_4_to_n5_3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_5_0" to="n5_5_to_n5_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_5_1" to="n5_5_to_n4_5" fromLane="0" toLane="0" via=":n5_5_9_0" dir="l" state="m"/>
    <connection from=":n5_5_9" to="n5_5_to_n4_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_5_2" to="n5_5_to_n5_6" fromLane="0" toLane="0" via=":n5_5_10_0" dir="t" state="m"/>
    <connection from=":n5_5_10" to="n5_5_to_n5_6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_5_3" to="n5_5_to_n5_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_5_4" to="n5_5_to_n5_4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_5_5" to="n5_5_to_n4_5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_5_6" to="n5_5_to_n4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n5_5_7" to="n5_5_to_n5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_5_8" to="n5_5_to_n5_4" fromLane="0" toLane="0" via=":n5_5_11_0" dir="t" state="m"/>
    <connection from=":n5_5_11" to="n5_5_to_n5_4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":n5_6_0" to="n5_6_to_n5_5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n5_6_1" to="n5_6_to_n4_6" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
