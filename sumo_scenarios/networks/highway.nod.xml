<?xml version="1.0" encoding="UTF-8"?>
<!-- Straight 3-lane highway, 5 km east-bound: 60+ s at 20 m/s with room for traffic ahead. -->
<nodes>
    <node id="hw_start" x="0.0" y="0.0" type="priority"/>
    <node id="hw_end" x="5000.0" y="0.0" type="priority"/>
</nodes>
