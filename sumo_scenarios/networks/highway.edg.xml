<?xml version="1.0" encoding="UTF-8"?>
<!-- One edge, 3 lanes of 3.5 m, 33.33 m/s (120 km/h); lane 0 is the rightmost. -->
<edges>
    <edge id="hw" from="hw_start" to="hw_end" priority="1" numLanes="3" speed="33.33" width="3.5"/>
</edges>
