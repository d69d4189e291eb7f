<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Kerr a = 0.9 thin disk 6–20 M seen by a ZAMO at r = 100 M, inclination 80°, 28° rectilinear (pinhole) field, 128×128;
     GYOTO's default integrator (runge_kutta_fehlberg78, default tolerances). Equivalent xPRIMEray scene: kerr-disk-128.json. -->
<Scenery>
  <Metric kind="KerrBL">
    <Mass unit="sunmass"> 1 </Mass>
    <Spin> 0.9 </Spin>
  </Metric>
  <Screen>
    <Distance unit="geometrical"> 100 </Distance>
    <Time unit="geometrical_time"> 100 </Time>
    <FieldOfView unit="degree"> 28 </FieldOfView>
    <Inclination unit="degree"> 80 </Inclination>
    <PALN> 3.14159265358979323846 </PALN>
    <Argument> 0 </Argument>
    <Resolution> 128 </Resolution>
    <AngleKind>Rectilinear</AngleKind>
    <ObserverKind>ZAMO</ObserverKind>
  </Screen>
  <Astrobj kind="ThinDisk">
    <InnerRadius> 6 </InnerRadius>
    <OuterRadius> 20 </OuterRadius>
    <RMax> 200 </RMax>
  </Astrobj>
  <Quantities> Intensity </Quantities>
</Scenery>
