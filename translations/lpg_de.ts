<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>Channel</name>
    <message>
        <source>Arm</source>
        <translation>Stiel</translation>
    </message>
    <message>
        <source>Arm acceleration</source>
        <translation>Stielbeschleunigung</translation>
    </message>
    <message>
        <source>Arm cylinder force</source>
        <translation>Kraft Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder length</source>
        <translation>Länge Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder pressure</source>
        <translation>Druck Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder speed</source>
        <translation>Geschwindigkeit Stielzylinder</translation>
    </message>
    <message>
        <source>Arm demand</source>
        <translation>Leistungsbedarf Stiel</translation>
    </message>
    <message>
        <source>Arm joint torque</source>
        <translation>Gelenkmoment Stiel</translation>
    </message>
    <message>
        <source>Arm power</source>
        <translation>Leistung Stiel</translation>
    </message>
    <message>
        <source>Arm rate</source>
        <translation>Stielgeschwindigkeit</translation>
    </message>
    <message>
        <source>Arm recoverable</source>
        <translation>Rückgewinnbare Leistung Stiel</translation>
    </message>
    <message>
        <source>Axle power</source>
        <translation>Achsleistung</translation>
    </message>
    <message>
        <source>Boom</source>
        <translation>Ausleger</translation>
    </message>
    <message>
        <source>Boom acceleration</source>
        <translation>Auslegerbeschleunigung</translation>
    </message>
    <message>
        <source>Boom cylinder force</source>
        <translation>Kraft Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder length</source>
        <translation>Länge Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder pressure</source>
        <translation>Druck Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder speed</source>
        <translation>Geschwindigkeit Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom demand</source>
        <translation>Leistungsbedarf Ausleger</translation>
    </message>
    <message>
        <source>Boom joint torque</source>
        <translation>Gelenkmoment Ausleger</translation>
    </message>
    <message>
        <source>Boom power</source>
        <translation>Leistung Ausleger</translation>
    </message>
    <message>
        <source>Boom rate</source>
        <translation>Auslegergeschwindigkeit</translation>
    </message>
    <message>
        <source>Boom recoverable</source>
        <translation>Rückgewinnbare Leistung Ausleger</translation>
    </message>
    <message>
        <source>Breakout force</source>
        <translation>Losbrechkraft</translation>
    </message>
    <message>
        <source>Breakout power</source>
        <translation>Losbrechleistung</translation>
    </message>
    <message>
        <source>Bucket</source>
        <translation>Löffel</translation>
    </message>
    <message>
        <source>Bucket acceleration</source>
        <translation>Löffelbeschleunigung</translation>
    </message>
    <message>
        <source>Bucket cylinder force</source>
        <translation>Kraft Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder length</source>
        <translation>Länge Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder pressure</source>
        <translation>Druck Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder speed</source>
        <translation>Geschwindigkeit Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket demand</source>
        <translation>Leistungsbedarf Löffel</translation>
    </message>
    <message>
        <source>Bucket joint torque</source>
        <translation>Gelenkmoment Löffel</translation>
    </message>
    <message>
        <source>Bucket power</source>
        <translation>Leistung Löffel</translation>
    </message>
    <message>
        <source>Bucket rate</source>
        <translation>Löffelgeschwindigkeit</translation>
    </message>
    <message>
        <source>Bucket recoverable</source>
        <translation>Rückgewinnbare Leistung Löffel</translation>
    </message>
    <message>
        <source>Cumulative energy demand</source>
        <translation>Kumulierter Energiebedarf</translation>
    </message>
    <message>
        <source>Cutting edge x</source>
        <translation>Schneidkante x</translation>
    </message>
    <message>
        <source>Cutting edge y</source>
        <translation>Schneidkante y</translation>
    </message>
    <message>
        <source>Drawbar power</source>
        <translation>Zugleistung</translation>
    </message>
    <message>
        <source>Drive demand</source>
        <translation>Leistungsbedarf Fahrantrieb</translation>
    </message>
    <message>
        <source>Drive power</source>
        <translation>Leistung Fahrantrieb</translation>
    </message>
    <message>
        <source>Drive recoverable</source>
        <translation>Rückgewinnbare Leistung Fahrantrieb</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>Hubwerk</translation>
    </message>
    <message>
        <source>Hitch acceleration</source>
        <translation>Hubwerksbeschleunigung</translation>
    </message>
    <message>
        <source>Hitch cylinder force</source>
        <translation>Kraft Hubwerkszylinder</translation>
    </message>
    <message>
        <source>Hitch cylinder pressure</source>
        <translation>Druck Hubwerkszylinder</translation>
    </message>
    <message>
        <source>Hitch cylinder speed</source>
        <translation>Geschwindigkeit Hubwerkszylinder</translation>
    </message>
    <message>
        <source>Hitch demand</source>
        <translation>Leistungsbedarf Hubwerk</translation>
    </message>
    <message>
        <source>Hitch power</source>
        <translation>Leistung Hubwerk</translation>
    </message>
    <message>
        <source>Hitch rate</source>
        <translation>Hubwerksgeschwindigkeit</translation>
    </message>
    <message>
        <source>Hitch recoverable</source>
        <translation>Rückgewinnbare Leistung Hubwerk</translation>
    </message>
    <message>
        <source>Implement draft</source>
        <translation>Zugkraftbedarf Anbaugerät</translation>
    </message>
    <message>
        <source>Lift</source>
        <translation>Hub</translation>
    </message>
    <message>
        <source>Lift acceleration</source>
        <translation>Hubbeschleunigung</translation>
    </message>
    <message>
        <source>Lift arm</source>
        <translation>Hubarm</translation>
    </message>
    <message>
        <source>Lift arm acceleration</source>
        <translation>Hubarmbeschleunigung</translation>
    </message>
    <message>
        <source>Lift arm rate</source>
        <translation>Hubarmgeschwindigkeit</translation>
    </message>
    <message>
        <source>Lift cylinder force</source>
        <translation>Kraft Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder length</source>
        <translation>Länge Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder pressure</source>
        <translation>Druck Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder speed</source>
        <translation>Geschwindigkeit Hubzylinder</translation>
    </message>
    <message>
        <source>Lift demand</source>
        <translation>Leistungsbedarf Hub</translation>
    </message>
    <message>
        <source>Lift joint torque</source>
        <translation>Gelenkmoment Hubarm</translation>
    </message>
    <message>
        <source>Lift power</source>
        <translation>Leistung Hub</translation>
    </message>
    <message>
        <source>Lift rate</source>
        <translation>Hubgeschwindigkeit</translation>
    </message>
    <message>
        <source>Lift recoverable</source>
        <translation>Rückgewinnbare Leistung Hub</translation>
    </message>
    <message>
        <source>PTO</source>
        <translation>Zapfwelle</translation>
    </message>
    <message>
        <source>PTO acceleration</source>
        <translation>Zapfwellen-Ruck</translation>
    </message>
    <message>
        <source>PTO demand</source>
        <translation>Leistungsbedarf Zapfwelle</translation>
    </message>
    <message>
        <source>PTO power</source>
        <translation>Leistung Zapfwelle</translation>
    </message>
    <message>
        <source>PTO rate</source>
        <translation>Zapfwellen-Drehzahländerung</translation>
    </message>
    <message>
        <source>PTO recoverable</source>
        <translation>Rückgewinnbare Leistung Zapfwelle</translation>
    </message>
    <message>
        <source>PTO torque</source>
        <translation>Drehmoment Zapfwelle</translation>
    </message>
    <message>
        <source>Payload</source>
        <translation>Nutzlast</translation>
    </message>
    <message>
        <source>Penetration force</source>
        <translation>Eindringkraft</translation>
    </message>
    <message>
        <source>Slewing-ring friction</source>
        <translation>Reibmoment Drehkranz</translation>
    </message>
    <message>
        <source>Soil cutting force</source>
        <translation>Bodenschnittkraft</translation>
    </message>
    <message>
        <source>Soil cutting power</source>
        <translation>Bodenschnittleistung</translation>
    </message>
    <message>
        <source>Swing</source>
        <translation>Drehwerk</translation>
    </message>
    <message>
        <source>Swing acceleration</source>
        <translation>Drehbeschleunigung</translation>
    </message>
    <message>
        <source>Swing demand</source>
        <translation>Leistungsbedarf Drehwerk</translation>
    </message>
    <message>
        <source>Swing inertia</source>
        <translation>Trägheitsmoment Drehwerk</translation>
    </message>
    <message>
        <source>Swing power</source>
        <translation>Leistung Drehwerk</translation>
    </message>
    <message>
        <source>Swing rate</source>
        <translation>Drehgeschwindigkeit</translation>
    </message>
    <message>
        <source>Swing recoverable</source>
        <translation>Rückgewinnbare Leistung Drehwerk</translation>
    </message>
    <message>
        <source>Swing torque</source>
        <translation>Drehmoment Drehwerk</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>Neigung</translation>
    </message>
    <message>
        <source>Tilt acceleration</source>
        <translation>Neigebeschleunigung</translation>
    </message>
    <message>
        <source>Tilt cylinder force</source>
        <translation>Kraft Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder length</source>
        <translation>Länge Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder pressure</source>
        <translation>Druck Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder speed</source>
        <translation>Geschwindigkeit Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt demand</source>
        <translation>Leistungsbedarf Neigung</translation>
    </message>
    <message>
        <source>Tilt joint torque</source>
        <translation>Gelenkmoment Neigung</translation>
    </message>
    <message>
        <source>Tilt power</source>
        <translation>Leistung Neigung</translation>
    </message>
    <message>
        <source>Tilt rate</source>
        <translation>Neigegeschwindigkeit</translation>
    </message>
    <message>
        <source>Tilt recoverable</source>
        <translation>Rückgewinnbare Leistung Neigung</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Total demand</source>
        <translation>Leistungsbedarf gesamt</translation>
    </message>
    <message>
        <source>Total recoverable</source>
        <translation>Rückgewinnbare Leistung gesamt</translation>
    </message>
    <message>
        <source>Traction</source>
        <translation>Fahrantrieb</translation>
    </message>
    <message>
        <source>Traction force</source>
        <translation>Zugkraft</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>Fahrweg</translation>
    </message>
    <message>
        <source>Travel acceleration</source>
        <translation>Fahrbeschleunigung</translation>
    </message>
    <message>
        <source>Travel rate</source>
        <translation>Fahrgeschwindigkeit</translation>
    </message>
    <message>
        <source>Bucket</source>
        <comment>excavator</comment>
        <translation>Löffel</translation>
    </message>
    <message>
        <source>Bucket</source>
        <comment>wheel_loader</comment>
        <translation>Schaufel</translation>
    </message>
    <message>
        <source>Bucket acceleration</source>
        <comment>excavator</comment>
        <translation>Löffelbeschleunigung</translation>
    </message>
    <message>
        <source>Bucket acceleration</source>
        <comment>wheel_loader</comment>
        <translation>Schaufelbeschleunigung</translation>
    </message>
    <message>
        <source>Bucket cylinder force</source>
        <comment>excavator</comment>
        <translation>Kraft Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder length</source>
        <comment>excavator</comment>
        <translation>Länge Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder pressure</source>
        <comment>excavator</comment>
        <translation>Druck Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder speed</source>
        <comment>excavator</comment>
        <translation>Geschwindigkeit Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket demand</source>
        <comment>excavator</comment>
        <translation>Leistungsbedarf Löffel</translation>
    </message>
    <message>
        <source>Bucket joint torque</source>
        <comment>excavator</comment>
        <translation>Gelenkmoment Löffel</translation>
    </message>
    <message>
        <source>Bucket power</source>
        <comment>excavator</comment>
        <translation>Leistung Löffel</translation>
    </message>
    <message>
        <source>Bucket rate</source>
        <comment>excavator</comment>
        <translation>Löffelgeschwindigkeit</translation>
    </message>
    <message>
        <source>Bucket rate</source>
        <comment>wheel_loader</comment>
        <translation>Schaufelgeschwindigkeit</translation>
    </message>
    <message>
        <source>Bucket recoverable</source>
        <comment>excavator</comment>
        <translation>Rückgewinnbare Leistung Löffel</translation>
    </message>
    <message>
        <source>Tilt</source>
        <comment>forklift</comment>
        <translation>Neigung</translation>
    </message>
    <message>
        <source>Tilt</source>
        <comment>wheel_loader</comment>
        <translation>Kippen</translation>
    </message>
    <message>
        <source>Tilt acceleration</source>
        <comment>forklift</comment>
        <translation>Neigebeschleunigung</translation>
    </message>
    <message>
        <source>Tilt cylinder force</source>
        <comment>forklift</comment>
        <translation>Kraft Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder force</source>
        <comment>wheel_loader</comment>
        <translation>Kraft Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder length</source>
        <comment>wheel_loader</comment>
        <translation>Länge Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder pressure</source>
        <comment>forklift</comment>
        <translation>Druck Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder pressure</source>
        <comment>wheel_loader</comment>
        <translation>Druck Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder speed</source>
        <comment>forklift</comment>
        <translation>Geschwindigkeit Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder speed</source>
        <comment>wheel_loader</comment>
        <translation>Geschwindigkeit Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt demand</source>
        <comment>forklift</comment>
        <translation>Leistungsbedarf Neigung</translation>
    </message>
    <message>
        <source>Tilt demand</source>
        <comment>wheel_loader</comment>
        <translation>Leistungsbedarf Kippen</translation>
    </message>
    <message>
        <source>Tilt joint torque</source>
        <comment>forklift</comment>
        <translation>Gelenkmoment Neigung</translation>
    </message>
    <message>
        <source>Tilt joint torque</source>
        <comment>wheel_loader</comment>
        <translation>Gelenkmoment Kippen</translation>
    </message>
    <message>
        <source>Tilt power</source>
        <comment>forklift</comment>
        <translation>Leistung Neigung</translation>
    </message>
    <message>
        <source>Tilt power</source>
        <comment>wheel_loader</comment>
        <translation>Leistung Kippen</translation>
    </message>
    <message>
        <source>Tilt rate</source>
        <comment>forklift</comment>
        <translation>Neigegeschwindigkeit</translation>
    </message>
    <message>
        <source>Tilt recoverable</source>
        <comment>forklift</comment>
        <translation>Rückgewinnbare Leistung Neigung</translation>
    </message>
    <message>
        <source>Tilt recoverable</source>
        <comment>wheel_loader</comment>
        <translation>Rückgewinnbare Leistung Kippen</translation>
    </message>
</context>
<context>
    <name>Check</name>
    <message>
        <source>beyond ±%1 %2</source>
        <translation>außerhalb ±%1 %2</translation>
    </message>
    <message>
        <source>above %1 %2</source>
        <translation>über %1 %2</translation>
    </message>
    <message>
        <source>below %1 %2</source>
        <translation>unter %1 %2</translation>
    </message>
    <message>
        <source>outside %1 … %2 %3</source>
        <translation>außerhalb %1 … %2 %3</translation>
    </message>
    <message>
        <source>%1 reaches %2 %3 at t = %4 s, %5 (%6; first at t = %7 s, %8 samples)</source>
        <translation>%1 erreicht %2 %3 bei t = %4 s, %5 (%6; erstmals bei t = %7 s, %8 Abtastwerte)</translation>
    </message>
    <message>
        <source>%1 cylinder length %2 … %3 m (stroke used %4 m)</source>
        <translation>Zylinder %1: Länge %2 … %3 m (genutzter Hub %4 m)</translation>
    </message>
    <message>
        <source> in each of the %1 cycles</source>
        <translation> in jedem der %1 Zyklen</translation>
    </message>
    <message>
        <source> in the cycle</source>
        <translation> im Zyklus</translation>
    </message>
    <message>
        <source> in cycle %1</source>
        <translation> in Zyklus %1</translation>
    </message>
    <message>
        <source>%1 cylinder: %2 more cycles (all of them in the summary JSON)</source>
        <translation>Zylinder %1: %2 weitere Zyklen (alle in der JSON-Zusammenfassung)</translation>
    </message>
    <message>
        <source>&quot;%1&quot; says the %2 is at %3 %4, but it is at %5 %4 (t = %6 s); LPG uses the tracked pose</source>
        <translation>&quot;%1&quot; gibt für %2 den Wert %3 %4 an, tatsächlich sind es %5 %4 (t = %6 s); LPG verwendet die fortgeschriebene Stellung</translation>
    </message>
    <message>
        <source>at t = %1 s: %2</source>
        <translation>bei t = %1 s: %2</translation>
    </message>
    <message>
        <source> (%1 samples)</source>
        <translation> (%1 Abtastwerte)</translation>
    </message>
    <message>
        <source>unknown implement &quot;%1&quot;</source>
        <translation>unbekanntes Anbaugerät &quot;%1&quot;</translation>
    </message>
    <message>
        <source>give &quot;tools&quot; or &quot;rows&quot;, not both</source>
        <translation>&quot;tools&quot; oder &quot;rows&quot; angeben, nicht beides</translation>
    </message>
    <message>
        <source>the %1 needs its working width &quot;width&quot; [m]%2</source>
        <translation>für %1 wird die Arbeitsbreite &quot;width&quot; [m] benötigt%2</translation>
    </message>
    <message>
        <source> (it sets the size class)</source>
        <translation> (sie bestimmt die Größenklasse)</translation>
    </message>
    <message>
        <source>the %1&apos;s draft is per %2: give &quot;%3&quot;</source>
        <translation>der Zugkraftbedarf von %1 gilt je %2: &quot;%3&quot; angeben</translation>
    </message>
    <message>
        <source>row</source>
        <translation>Reihe</translation>
    </message>
    <message>
        <source>tool</source>
        <translation>Werkzeug</translation>
    </message>
    <message>
        <source>the %1 needs its working depth &quot;depth_cm&quot; [cm]</source>
        <translation>für %1 wird die Arbeitstiefe &quot;depth_cm&quot; [cm] benötigt</translation>
    </message>
    <message>
        <source>the %1&apos;s draft has no depth term; &quot;depth_cm&quot; is ignored</source>
        <translation>der Zugkraftbedarf von %1 hängt nicht von der Arbeitstiefe ab; &quot;depth_cm&quot; wird ignoriert</translation>
    </message>
    <message>
        <source>give the soil &quot;texture&quot; (fine, medium or coarse)</source>
        <translation>Bodenart &quot;texture&quot; angeben (fine, medium oder coarse)</translation>
    </message>
    <message>
        <source>give the traction &quot;surface&quot; (firm, tilled or soft)</source>
        <translation>Untergrund &quot;surface&quot; für den Fahrantrieb angeben (firm, tilled oder soft)</translation>
    </message>
    <message>
        <source>give the PTO &quot;implement&quot; or its power &quot;P_set_kW&quot;</source>
        <translation>für die Zapfwelle das Gerät &quot;implement&quot; oder die Leistung &quot;P_set_kW&quot; angeben</translation>
    </message>
    <message>
        <source>the %1 needs its working width &quot;width&quot; [m]</source>
        <translation>für %1 wird die Arbeitsbreite &quot;width&quot; [m] benötigt</translation>
    </message>
    <message>
        <source>the %1 needs its throughput &quot;throughput_t_h&quot; [t/h]</source>
        <translation>für %1 wird der Durchsatz &quot;throughput_t_h&quot; [t/h] benötigt</translation>
    </message>
    <message>
        <source>the traction force %1 kN exceeds the adhesion limit %2·m·g = %3 kN: the wheels would spin</source>
        <translation>die Zugkraft %1 kN übersteigt die Kraftschlussgrenze %2·m·g = %3 kN: die Räder würden durchdrehen</translation>
    </message>
    <message>
        <source>the tractor needs %1 kW (drive %2, PTO %3, hitch %4 kW) at %5 km/h, above its rated power of %6 kW</source>
        <translation>der Traktor benötigt bei %5 km/h %1 kW (Fahrantrieb %2, Zapfwelle %3, Hubwerk %4 kW), mehr als seine Nennleistung von %6 kW</translation>
    </message>
    <message>
        <source>load %1 kg is above the rated capacity of %2 kg (at the load centre %3 m)</source>
        <translation>die Last %1 kg liegt über der Nenntragfähigkeit von %2 kg (bei Lastschwerpunktabstand %3 m)</translation>
    </message>
    <message>
        <source>the rated lifting speed (laden)</source>
        <translation>der Nenn-Hubgeschwindigkeit (mit Last)</translation>
    </message>
    <message>
        <source>the rated lowering speed</source>
        <translation>der Nenn-Senkgeschwindigkeit</translation>
    </message>
    <message>
        <source>the rated travel speed</source>
        <translation>der Nenn-Fahrgeschwindigkeit</translation>
    </message>
    <message>
        <source>velocity_max %1 m/s is above %2 of %3 m/s</source>
        <translation>velocity_max %1 m/s liegt über %2 von %3 m/s</translation>
    </message>
</context>
<context>
    <name>Csv</name>
    <message>
        <source>channel %1 is not finite (%2) at t = %3 s; no file was written</source>
        <translation>Kanal %1 ist bei t = %3 s nicht endlich (%2); es wurde keine Datei geschrieben</translation>
    </message>
    <message>
        <source>write failed</source>
        <translation>Schreiben fehlgeschlagen</translation>
    </message>
    <message>
        <source>the export was cancelled; no file was written</source>
        <translation>der Export wurde abgebrochen; es wurde keine Datei geschrieben</translation>
    </message>
</context>
<context>
    <name>Ensemble</name>
    <message>
        <source>%1: not a partial ensemble summary (%2)</source>
        <translation>%1: keine Teilzusammenfassung eines Ensembles (%2)</translation>
    </message>
    <message>
        <source>it has no &quot;shard&quot;: merge the parts written with --shard K/M</source>
        <translation>sie hat kein &quot;shard&quot;: zusammenführen lassen sich die mit --shard K/M geschriebenen Teile</translation>
    </message>
    <message>
        <source>merge needs at least one partial summary</source>
        <translation>merge braucht mindestens eine Teilzusammenfassung</translation>
    </message>
    <message>
        <source>plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>seed</source>
        <translation>Startwert (seed)</translation>
    </message>
    <message>
        <source>variability settings</source>
        <translation>Variabilitätseinstellungen</translation>
    </message>
    <message>
        <source>band window</source>
        <translation>Bandfenster</translation>
    </message>
    <message>
        <source>record keys (powertrain variants)</source>
        <translation>Datensatzschlüssel (Antriebsvarianten)</translation>
    </message>
    <message>
        <source>%1 and %2 are parts of different ensembles (%3 differ)</source>
        <translation>%1 und %2 gehören zu verschiedenen Ensembles (%3 unterscheiden sich)</translation>
    </message>
    <message>
        <source>%1: variant %2 is beyond N = %3</source>
        <translation>%1: Variante %2 liegt jenseits von N = %3</translation>
    </message>
    <message>
        <source>%1 (in %2 and %3)</source>
        <translation>%1 (in %2 und %3)</translation>
    </message>
    <message>
        <source>doubled variants: %1</source>
        <translation>doppelte Varianten: %1</translation>
    </message>
    <message>
        <source>%1 of %2 variants are missing: %3</source>
        <translation>%1 von %2 Varianten fehlen: %3</translation>
    </message>
</context>
<context>
    <name>Files</name>
    <message>
        <source>%1: no such file</source>
        <translation>%1: Datei nicht vorhanden</translation>
    </message>
    <message>
        <source>%1: is a directory, not a file</source>
        <translation>%1: ist ein Verzeichnis, keine Datei</translation>
    </message>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation>%1: kann nicht geöffnet werden (%2)</translation>
    </message>
    <message>
        <source>%1: the file is too large (%2 MB; at most %3 MB)</source>
        <translation>%1: die Datei ist zu groß (%2 MB; höchstens %3 MB)</translation>
    </message>
    <message>
        <source>%1: read error (%2)</source>
        <translation>%1: Lesefehler (%2)</translation>
    </message>
    <message>
        <source>cannot write %1: the directory %2 does not exist</source>
        <translation>%1 kann nicht geschrieben werden: das Verzeichnis %2 existiert nicht</translation>
    </message>
    <message>
        <source>cannot write %1: it is a directory</source>
        <translation>%1 kann nicht geschrieben werden: es ist ein Verzeichnis</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>writing %1 was aborted</source>
        <translation>das Schreiben von %1 wurde abgebrochen</translation>
    </message>
    <message>
        <source>LPG&apos;s data directory (share/lpg with machines/ and examples/) was not found; set LPG_DATA_DIR</source>
        <translation>das Datenverzeichnis von LPG (share/lpg mit machines/ und examples/) wurde nicht gefunden; LPG_DATA_DIR setzen</translation>
    </message>
    <message>
        <source>the plan is too large: %1 (LPG plans hold at most %2 tasks)</source>
        <translation>der Plan ist zu groß: %1 (LPG-Pläne enthalten höchstens %2 Aufgaben)</translation>
    </message>
    <message>
        <source> — this looks like a paper listing; import it with &apos;lpg-cli import&apos; or File → Import paper listing</source>
        <translation> — dies scheint ein Listing aus dem Paper zu sein; zum Importieren &apos;lpg-cli import&apos; oder Datei → Listing aus dem Paper importieren verwenden</translation>
    </message>
    <message>
        <source>no &quot;id&quot;</source>
        <translation>kein „id“</translation>
    </message>
</context>
<context>
    <name>Fleet</name>
    <message>
        <source>allows no hour of the year (weekdays, hours, month weights and season leave nothing)</source>
        <translation>lässt keine Stunde des Jahres zu (Wochentage, Uhrzeiten, Monatsgewichte und Saison lassen nichts übrig)</translation>
    </message>
    <message>
        <source>%1 h is more than the schedule allows: at most %2 h (Σ month weight over the allowed hours / the largest weight)</source>
        <translation>%1 h sind mehr, als der Zeitplan zulässt: höchstens %2 h (Σ Monatsgewicht über die zulässigen Stunden / größtes Gewicht)</translation>
    </message>
    <message>
        <source>the hourly load curve does not add up to the annual figures (relative residual %1)</source>
        <translation>der stündliche Lastgang ergibt nicht die Jahreswerte (relativer Rest %1)</translation>
    </message>
    <message>
        <source>machines</source>
        <translation>Maschinen</translation>
    </message>
    <message>
        <source>operating h</source>
        <translation>Betriebs-h</translation>
    </message>
    <message>
        <source>diesel l</source>
        <translation>Diesel l</translation>
    </message>
    <message>
        <source>diesel TWh</source>
        <translation>Diesel TWh</translation>
    </message>
    <message>
        <source>HVO l</source>
        <translation>HVO l</translation>
    </message>
    <message>
        <source>HVO TWh</source>
        <translation>HVO TWh</translation>
    </message>
    <message>
        <source>grid TWh</source>
        <translation>Netz TWh</translation>
    </message>
    <message>
        <source>H₂ t</source>
        <translation>H₂ t</translation>
    </message>
    <message>
        <source>H₂ TWh</source>
        <translation>H₂ TWh</translation>
    </message>
    <message>
        <source>CO₂ fossil t</source>
        <translation>CO₂ fossil t</translation>
    </message>
    <message>
        <source>CO₂ biogenic t</source>
        <translation>CO₂ biogen t</translation>
    </message>
    <message>
        <source>class / category</source>
        <translation>Klasse / Kategorie</translation>
    </message>
    <message>
        <source>total</source>
        <translation>gesamt</translation>
    </message>
    <message>
        <source>fleet: %1, %2 (%3, %4 h)</source>
        <translation>Flotte: %1, %2 (%3, %4 h)</translation>
    </message>
    <message>
        <source>peak hour of the total:</source>
        <translation>Spitzenstunde der Summe:</translation>
    </message>
    <message>
        <source>at</source>
        <translation>am</translation>
    </message>
    <message>
        <source>class &quot;%1&quot;</source>
        <translation>Klasse „%1“</translation>
    </message>
    <message>
        <source>unknown key%1</source>
        <translation>unbekannter Schlüssel%1</translation>
    </message>
    <message>
        <source>must be an object, got %1</source>
        <translation>muss ein Objekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>nichts</translation>
    </message>
    <message>
        <source>is missing</source>
        <translation>fehlt</translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation>muss eine Zahl sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be a whole number in [%1, %2], got %3</source>
        <translation>muss eine ganze Zahl in [%1, %2] sein, ist aber %3</translation>
    </message>
    <message>
        <source>must be in [%1, %2], got %3</source>
        <translation>muss in [%1, %2] liegen, ist aber %3</translation>
    </message>
    <message>
        <source>must be a non-empty text, got %1</source>
        <translation>muss ein nicht leerer Text sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be a non-empty list, got %1</source>
        <translation>muss eine nicht leere Liste sein, ist aber %1</translation>
    </message>
    <message>
        <source>the shares sum to %1, not 1</source>
        <translation>die Anteile ergeben %1, nicht 1</translation>
    </message>
    <message>
        <source>must be a non-empty list of ISO weekdays (1 = Monday … 7 = Sunday), got %1</source>
        <translation>muss eine nicht leere Liste von ISO-Wochentagen sein (1 = Montag … 7 = Sonntag), ist aber %1</translation>
    </message>
    <message>
        <source>weekday %1 is listed twice</source>
        <translation>Wochentag %1 steht zweimal in der Liste</translation>
    </message>
    <message>
        <source>must be after start_h (%1 h), got %2 h; an overnight shift is two classes</source>
        <translation>muss nach start_h (%1 h) liegen, ist aber %2 h; eine Nachtschicht sind zwei Klassen</translation>
    </message>
    <message>
        <source>must be a list of 12 numbers ≥ 0 (January … December), got %1</source>
        <translation>muss eine Liste von 12 Zahlen ≥ 0 sein (Januar … Dezember), ist aber %1</translation>
    </message>
    <message>
        <source>must be [first_day, last_day] (days of the year, 1 … 366), got %1</source>
        <translation>muss [erster_Tag, letzter_Tag] sein (Tage des Jahres, 1 … 366), ist aber %1</translation>
    </message>
    <message>
        <source>the class id &quot;%1&quot; is used twice</source>
        <translation>die Klassen-ID „%1“ wird zweimal verwendet</translation>
    </message>
    <message>
        <source>must be &quot;lpg-fleet&quot;, got %1</source>
        <translation>muss „lpg-fleet“ sein, ist aber %1</translation>
    </message>
    <message>
        <source>version %1 is not supported (this LPG reads version %2)</source>
        <translation>Version %1 wird nicht unterstützt (dieses LPG liest Version %2)</translation>
    </message>
    <message>
        <source>timezone: &quot;%1&quot; is not a known time zone (an IANA id such as &quot;Europe/Berlin&quot; or &quot;UTC&quot;; Debian&apos;s tzdata package provides them)</source>
        <translation>timezone: „%1“ ist keine bekannte Zeitzone (eine IANA-ID wie „Europe/Berlin“ oder „UTC“; Debians Paket tzdata stellt sie bereit)</translation>
    </message>
    <message>
        <source>plan &quot;%1&quot;</source>
        <translation>Plan „%1“</translation>
    </message>
    <message>
        <source>a charging window is only for battery variants (drive &quot;battery&quot;)</source>
        <translation>ein Ladefenster gibt es nur für Batterievarianten (Antrieb „battery“)</translation>
    </message>
    <message>
        <source>the computation was cancelled</source>
        <translation>die Berechnung wurde abgebrochen</translation>
    </message>
    <message>
        <source>neither a bundled example (lpg-cli examples lists them) nor a file (%1)</source>
        <translation>weder ein mitgeliefertes Beispiel (lpg-cli examples listet sie) noch eine Datei (%1)</translation>
    </message>
</context>
<context>
    <name>Implement</name>
    <message>
        <source>Disk mower</source>
        <translation>Scheibenmähwerk</translation>
    </message>
    <message>
        <source>Field cultivator, primary tillage</source>
        <translation>Grubber, Grundbodenbearbeitung</translation>
    </message>
    <message>
        <source>Field cultivator, secondary tillage</source>
        <translation>Grubber, Saatbettbereitung</translation>
    </message>
    <message>
        <source>Grain drill</source>
        <translation>Drillmaschine</translation>
    </message>
    <message>
        <source>Large round baler</source>
        <translation>Rundballenpresse (groß)</translation>
    </message>
    <message>
        <source>Large square baler</source>
        <translation>Großpackenpresse</translation>
    </message>
    <message>
        <source>Moldboard plough</source>
        <translation>Streichblechpflug</translation>
    </message>
    <message>
        <source>Row planter, drawn</source>
        <translation>Einzelkornsägerät, gezogen</translation>
    </message>
    <message>
        <source>Row planter, mounted</source>
        <translation>Einzelkornsägerät, angebaut</translation>
    </message>
    <message>
        <source>Small square baler</source>
        <translation>Kleinballenpresse</translation>
    </message>
    <message>
        <source>Subsoiler</source>
        <translation>Tieflockerer</translation>
    </message>
    <message>
        <source>Tandem disk harrow, primary tillage</source>
        <translation>Tandem-Scheibenegge, Grundbodenbearbeitung</translation>
    </message>
    <message>
        <source>Tandem disk harrow, secondary tillage</source>
        <translation>Tandem-Scheibenegge, Saatbettbereitung</translation>
    </message>
</context>
<context>
    <name>Json</name>
    <message>
        <source>line %1, column %2: %3</source>
        <translation>Zeile %1, Spalte %2: %3</translation>
    </message>
    <message>
        <source>the file is empty</source>
        <translation>die Datei ist leer</translation>
    </message>
    <message>
        <source>unexpected text after the end of the document: %1</source>
        <translation>unerwarteter Text nach dem Ende des Dokuments: %1</translation>
    </message>
    <message>
        <source>the listing is empty</source>
        <translation>das Listing ist leer</translation>
    </message>
    <message>
        <source>expected a list of task dicts after &apos;%1&apos;</source>
        <translation>nach „%1“ wird eine Liste von Aufgaben-Dicts erwartet</translation>
    </message>
    <message>
        <source>unexpected text after the listing: %1 (a listing holds one list of task dicts and no Python statements)</source>
        <translation>unerwarteter Text nach dem Listing: %1 (ein Listing enthält eine Liste von Aufgaben-Dicts und keine Python-Anweisungen)</translation>
    </message>
    <message>
        <source>the file is not valid UTF-8 (byte 0x%1 at offset %2)</source>
        <translation>die Datei ist kein gültiges UTF-8 (Byte 0x%1 an Position %2)</translation>
    </message>
    <message>
        <source>the file contains a NUL byte (is it a binary file?)</source>
        <translation>die Datei enthält ein NUL-Byte (ist es eine Binärdatei?)</translation>
    </message>
    <message>
        <source>end of file</source>
        <translation>Dateiende</translation>
    </message>
    <message>
        <source>the document has more than %1 values</source>
        <translation>das Dokument hat mehr als %1 Werte</translation>
    </message>
    <message>
        <source>unexpected end of file: a value is missing</source>
        <translation>unerwartetes Dateiende: ein Wert fehlt</translation>
    </message>
    <message>
        <source>expected a value, found %1</source>
        <translation>erwartet wird ein Wert, gefunden: %1</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a valid JSON number; values must be finite</source>
        <translation>„%1“ ist keine gültige JSON-Zahl; Werte müssen endlich sein</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is Python syntax; JSON uses true, false and null (use Import paper listing for Python-style text)</source>
        <translation>„%1“ ist Python-Syntax; JSON verwendet true, false und null (für Text im Python-Stil: Listing aus dem Paper importieren)</translation>
    </message>
    <message>
        <source>expected a value, found &apos;%1&apos;</source>
        <translation>erwartet wird ein Wert, gefunden: „%1“</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not allowed: values must be finite numbers</source>
        <translation>„%1“ ist nicht erlaubt: Werte müssen endliche Zahlen sein</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a literal value (a listing may contain only numbers, strings, lists and dicts, not variables or code)</source>
        <translation>„%1“ ist kein Literal (ein Listing darf nur Zahlen, Zeichenketten, Listen und Dicts enthalten, keine Variablen oder Code)</translation>
    </message>
    <message>
        <source>a JSON number cannot start with &apos;+&apos;</source>
        <translation>eine JSON-Zahl darf nicht mit „+“ beginnen</translation>
    </message>
    <message>
        <source>malformed number: digits expected after the exponent</source>
        <translation>fehlerhafte Zahl: nach dem Exponenten werden Ziffern erwartet</translation>
    </message>
    <message>
        <source>malformed number %1</source>
        <translation>fehlerhafte Zahl %1</translation>
    </message>
    <message>
        <source>malformed number: unexpected &apos;%1&apos;</source>
        <translation>fehlerhafte Zahl: unerwartetes „%1“</translation>
    </message>
    <message>
        <source>malformed number %1: leading zeros are not allowed</source>
        <translation>fehlerhafte Zahl %1: führende Nullen sind nicht erlaubt</translation>
    </message>
    <message>
        <source>malformed number %1: digits are required around &apos;.&apos;</source>
        <translation>fehlerhafte Zahl %1: vor und nach „.“ sind Ziffern nötig</translation>
    </message>
    <message>
        <source>number %1 is out of range (values must be finite)</source>
        <translation>die Zahl %1 liegt außerhalb des Wertebereichs (Werte müssen endlich sein)</translation>
    </message>
    <message>
        <source>unterminated string (missing closing %1)</source>
        <translation>nicht abgeschlossene Zeichenkette (schließendes %1 fehlt)</translation>
    </message>
    <message>
        <source>unterminated string (line break inside a string)</source>
        <translation>nicht abgeschlossene Zeichenkette (Zeilenumbruch in einer Zeichenkette)</translation>
    </message>
    <message>
        <source>control character in a string</source>
        <translation>Steuerzeichen in einer Zeichenkette</translation>
    </message>
    <message>
        <source>unterminated string</source>
        <translation>nicht abgeschlossene Zeichenkette</translation>
    </message>
    <message>
        <source>invalid escape \&apos; in a JSON string</source>
        <translation>ungültige Escape-Sequenz \&apos; in einer JSON-Zeichenkette</translation>
    </message>
    <message>
        <source>unpaired surrogate in \u escape</source>
        <translation>ungepaartes Surrogat in einer \u-Escape-Sequenz</translation>
    </message>
    <message>
        <source>invalid surrogate pair in \u escape</source>
        <translation>ungültiges Surrogatpaar in einer \u-Escape-Sequenz</translation>
    </message>
    <message>
        <source>\u0000 is not allowed in a string</source>
        <translation>\u0000 ist in einer Zeichenkette nicht erlaubt</translation>
    </message>
    <message>
        <source>invalid escape \%1 in a string</source>
        <translation>ungültige Escape-Sequenz \%1 in einer Zeichenkette</translation>
    </message>
    <message>
        <source>invalid \u escape: four hex digits expected</source>
        <translation>ungültige \u-Escape-Sequenz: vier Hexadezimalziffern erwartet</translation>
    </message>
    <message>
        <source>nesting is deeper than %1 levels</source>
        <translation>die Verschachtelung ist tiefer als %1 Ebenen</translation>
    </message>
    <message>
        <source>unexpected end of file: the list opened here is not closed with &apos;%1&apos;</source>
        <translation>unerwartetes Dateiende: die hier geöffnete Liste wird nicht mit „%1“ geschlossen</translation>
    </message>
    <message>
        <source>a list has more than %1 entries</source>
        <translation>eine Liste hat mehr als %1 Einträge</translation>
    </message>
    <message>
        <source>trailing comma before &apos;%1&apos;</source>
        <translation>überzähliges Komma vor „%1“</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; or &apos;%1&apos; in a list, found %2</source>
        <translation>in einer Liste wird „,“ oder „%1“ erwartet, gefunden: %2</translation>
    </message>
    <message>
        <source>unexpected end of file: the object opened here is not closed with &apos;}&apos;</source>
        <translation>unerwartetes Dateiende: das hier geöffnete Objekt wird nicht mit „}“ geschlossen</translation>
    </message>
    <message>
        <source>keys must be in double quotes in JSON (use Import paper listing for Python-style text)</source>
        <translation>Schlüssel müssen in JSON in doppelten Anführungszeichen stehen (für Text im Python-Stil: Listing aus dem Paper importieren)</translation>
    </message>
    <message>
        <source>expected a quoted key, found %1</source>
        <translation>erwartet wird ein Schlüssel in Anführungszeichen, gefunden: %1</translation>
    </message>
    <message>
        <source>expected &apos;:&apos; after the key &quot;%1&quot;, found %2</source>
        <translation>nach dem Schlüssel &quot;%1&quot; wird „:“ erwartet, gefunden: %2</translation>
    </message>
    <message>
        <source>duplicate key &quot;%1&quot;</source>
        <translation>doppelter Schlüssel &quot;%1&quot;</translation>
    </message>
    <message>
        <source>trailing comma before &apos;}&apos;</source>
        <translation>überzähliges Komma vor „}“</translation>
    </message>
    <message>
        <source>expected &apos;,&apos; or &apos;}&apos; after the value of &quot;%1&quot;, found %2</source>
        <translation>nach dem Wert von &quot;%1&quot; wird „,“ oder „}“ erwartet, gefunden: %2</translation>
    </message>
    <message>
        <source>a boolean</source>
        <translation>ein Wahrheitswert</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>eine Zeichenkette</translation>
    </message>
    <message>
        <source>a list</source>
        <translation>eine Liste</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
</context>
<context>
    <name>Limit</name>
    <message>
        <source>p_max</source>
        <translation>p_max</translation>
    </message>
    <message>
        <source>the stroke</source>
        <translation>der Hub</translation>
    </message>
    <message>
        <source>the swing torque limit</source>
        <translation>die Drehmomentgrenze des Drehwerks</translation>
    </message>
</context>
<context>
    <name>Machine</name>
    <message>
        <source>&quot;%1&quot; must be %2, got %3</source>
        <translation>&quot;%1&quot; muss %2 sein, ist aber %3</translation>
    </message>
    <message>
        <source>a list of blocks</source>
        <translation>eine Liste von Blöcken</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>unknown key &quot;%1&quot; in %2%3</source>
        <translation>unbekannter Schlüssel &quot;%1&quot; in %2%3</translation>
    </message>
    <message>
        <source>missing &quot;%1&quot;</source>
        <translation>&quot;%1&quot; fehlt</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>eine Zeichenkette</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>eine Zahl</translation>
    </message>
    <message>
        <source>unknown parameter &quot;%1&quot;%2</source>
        <translation>unbekannter Parameter &quot;%1&quot;%2</translation>
    </message>
    <message>
        <source>must be an object, got %1</source>
        <translation>muss ein Objekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;type&quot; (a string) is required: one of %1</source>
        <translation>&quot;type&quot; (eine Zeichenkette) ist erforderlich: einer der Werte %1</translation>
    </message>
    <message>
        <source>unknown machine type &quot;%1&quot;%2; known: %3</source>
        <translation>unbekannter Maschinentyp &quot;%1&quot;%2; bekannt: %3</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;lpg-machine&quot;</source>
        <translation>&quot;format&quot; muss &quot;lpg-machine&quot; sein</translation>
    </message>
    <message>
        <source>&quot;version&quot; must be 1</source>
        <translation>&quot;version&quot; muss 1 sein</translation>
    </message>
    <message>
        <source>missing parameter &quot;%1&quot;</source>
        <translation>Parameter &quot;%1&quot; fehlt</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be one of %2, got &quot;%3&quot;</source>
        <translation>&quot;%1&quot; muss einer der Werte %2 sein, ist aber &quot;%3&quot;</translation>
    </message>
    <message>
        <source>%1, scaled to %2 kg</source>
        <translation>%1, skaliert auf %2 kg</translation>
    </message>
    <message>
        <source>a preset needs an &quot;id&quot;</source>
        <translation>eine Vorlage benötigt eine &quot;id&quot;</translation>
    </message>
    <message>
        <source>duplicate preset id &quot;%1&quot;</source>
        <translation>doppelte Vorlagen-ID &quot;%1&quot;</translation>
    </message>
    <message>
        <source>must be a preset reference or a machine object, got %1</source>
        <translation>muss ein Vorlagenverweis oder ein Maschinenobjekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>unknown key &quot;%1&quot; next to &quot;preset&quot; (allowed: preset, scale_to_mass, overrides)%2</source>
        <translation>unbekannter Schlüssel &quot;%1&quot; neben &quot;preset&quot; (zulässig: preset, scale_to_mass, overrides)%2</translation>
    </message>
    <message>
        <source>&quot;preset&quot; must be a string, got %1</source>
        <translation>&quot;preset&quot; muss eine Zeichenkette sein, ist aber %1</translation>
    </message>
    <message>
        <source>unknown machine preset &quot;%1&quot;%2; available: %3</source>
        <translation>unbekannte Maschinenvorlage &quot;%1&quot;%2; verfügbar: %3</translation>
    </message>
    <message>
        <source>&quot;scale_to_mass&quot; must be a mass in (0, 1e7] kg, got %1</source>
        <translation>&quot;scale_to_mass&quot; muss eine Masse in (0, 1e7] kg sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;overrides&quot; must be an object, got %1</source>
        <translation>&quot;overrides&quot; muss ein Objekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;%1&quot; cannot be overridden</source>
        <translation>&quot;%1&quot; kann nicht überschrieben werden</translation>
    </message>
    <message>
        <source>&quot;D_L&quot; must be &gt; 0 when &quot;mu&quot; &gt; 0</source>
        <translation>&quot;D_L&quot; muss &gt; 0 sein, wenn &quot;mu&quot; &gt; 0 ist</translation>
    </message>
    <message>
        <source>machine %1: the boom cylinder&apos;s base pin C (x_c, y_c) must not coincide with the boom foot A</source>
        <translation>Maschine %1: der untere Anlenkpunkt C des Auslegerzylinders (x_c, y_c) darf nicht mit dem Auslegerfußpunkt A zusammenfallen</translation>
    </message>
    <message>
        <source>machine %1: &quot;%2&quot; must be %3 %4, got %5</source>
        <translation>Maschine %1: &quot;%2&quot; muss %3 %4 sein, ist aber %5</translation>
    </message>
    <message>
        <source>a whole number in</source>
        <translation>eine ganze Zahl in</translation>
    </message>
    <message>
        <source>in</source>
        <translation>in</translation>
    </message>
    <message>
        <source>machine %1: &quot;%2&quot; must be one of %3, got &quot;%4&quot;</source>
        <translation>Maschine %1: &quot;%2&quot; muss einer der Werte %3 sein, ist aber &quot;%4&quot;</translation>
    </message>
    <message>
        <source>machine %1: %2 %3 (&quot;%4&quot;): &quot;%5&quot; must be %6, got %7</source>
        <translation>Maschine %1: %2 %3 (&quot;%4&quot;): &quot;%5&quot; muss %6 sein, ist aber %7</translation>
    </message>
    <message>
        <source>&gt; 0</source>
        <translation>&gt; 0</translation>
    </message>
    <message>
        <source>&gt;= 0</source>
        <translation>&gt;= 0</translation>
    </message>
    <message>
        <source>machine %1: %2 %3 (&quot;%4&quot;): &quot;d&quot; must be finite, got %5</source>
        <translation>Maschine %1: %2 %3 (&quot;%4&quot;): &quot;d&quot; muss endlich sein, ist aber %5</translation>
    </message>
    <message>
        <source>machine %1: %2</source>
        <translation>Maschine %1: %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be smaller than the bore (%2 mm), got %3 mm</source>
        <translation>&quot;%1&quot; muss kleiner als der Kolbendurchmesser (%2 mm) sein, ist aber %3 mm</translation>
    </message>
    <message>
        <source>&quot;%1&quot; (%2 m) must be greater than l_min (%3 m)</source>
        <translation>&quot;%1&quot; (%2 m) muss größer als l_min (%3 m) sein</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be +1 or −1, got 0</source>
        <translation>&quot;%1&quot; muss +1 oder −1 sein, ist aber 0</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must not be 0 (the cylinder would need an infinite force)</source>
        <translation>&quot;%1&quot; darf nicht 0 sein (der Zylinder bräuchte eine unendlich große Kraft)</translation>
    </message>
</context>
<context>
    <name>MachineCategory</name>
    <message>
        <source>Agriculture</source>
        <translation>Landwirtschaft</translation>
    </message>
    <message>
        <source>Construction</source>
        <translation>Bauwesen</translation>
    </message>
    <message>
        <source>Forestry</source>
        <translation>Forstwirtschaft</translation>
    </message>
    <message>
        <source>Industry</source>
        <translation>Industrie</translation>
    </message>
</context>
<context>
    <name>MachineParameter</name>
    <message>
        <source>Adhesion coefficient</source>
        <translation>Kraftschlussbeiwert</translation>
    </message>
    <message>
        <source>Arm</source>
        <translation>Stiel</translation>
    </message>
    <message>
        <source>Arm acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Stiel</translation>
    </message>
    <message>
        <source>Arm cylinder angle γ₀</source>
        <translation>Stielzylinderwinkel γ₀</translation>
    </message>
    <message>
        <source>Arm cylinder arm pin D–C&apos;</source>
        <translation>Stielzylinderbolzen am Stiel D–C&apos;</translation>
    </message>
    <message>
        <source>Arm cylinder arm pin from D</source>
        <translation>Stielzylinderbolzen am Stiel, Abstand zu D</translation>
    </message>
    <message>
        <source>Arm cylinder base pin B&apos;–D</source>
        <translation>Fußbolzen Stielzylinder B&apos;–D</translation>
    </message>
    <message>
        <source>Arm cylinder boom pin from D</source>
        <translation>Stielzylinderbolzen am Ausleger, Abstand zu D</translation>
    </message>
    <message>
        <source>Arm cylinder bore</source>
        <translation>Kolbendurchmesser Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder layout</source>
        <translation>Anordnung Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder longest length</source>
        <translation>Maximallänge Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder rod</source>
        <translation>Stangendurchmesser Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder sense</source>
        <translation>Wirkrichtung Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinder shortest length</source>
        <translation>Mindestlänge Stielzylinder</translation>
    </message>
    <message>
        <source>Arm cylinders</source>
        <translation>Anzahl Stielzylinder</translation>
    </message>
    <message>
        <source>Arm length</source>
        <translation>Stiellänge</translation>
    </message>
    <message>
        <source>Arm mass</source>
        <translation>Stielmasse</translation>
    </message>
    <message>
        <source>Back pressure while lowering</source>
        <translation>Gegendruck beim Senken</translation>
    </message>
    <message>
        <source>Bank density</source>
        <translation>Dichte (gewachsen)</translation>
    </message>
    <message>
        <source>Base pin C, x</source>
        <translation>Fußbolzen C, x</translation>
    </message>
    <message>
        <source>Base pin C, y</source>
        <translation>Fußbolzen C, y</translation>
    </message>
    <message>
        <source>Boom</source>
        <translation>Ausleger</translation>
    </message>
    <message>
        <source>Boom acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Ausleger</translation>
    </message>
    <message>
        <source>Boom cylinder angle γ₀</source>
        <translation>Auslegerzylinderwinkel γ₀</translation>
    </message>
    <message>
        <source>Boom cylinder base pin from A</source>
        <translation>Fußbolzen Auslegerzylinder, Abstand zu A</translation>
    </message>
    <message>
        <source>Boom cylinder boom pin from A</source>
        <translation>Auslegerzylinderbolzen am Ausleger, Abstand zu A</translation>
    </message>
    <message>
        <source>Boom cylinder bore</source>
        <translation>Kolbendurchmesser Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder longest length</source>
        <translation>Maximallänge Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder rod</source>
        <translation>Stangendurchmesser Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder sense</source>
        <translation>Wirkrichtung Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinder shortest length</source>
        <translation>Mindestlänge Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom cylinders</source>
        <translation>Anzahl Auslegerzylinder</translation>
    </message>
    <message>
        <source>Boom foot pin above ground</source>
        <translation>Höhe Auslegerfußbolzen über Boden</translation>
    </message>
    <message>
        <source>Boom length</source>
        <translation>Auslegerlänge</translation>
    </message>
    <message>
        <source>Boom mass</source>
        <translation>Auslegermasse</translation>
    </message>
    <message>
        <source>Boom pin distance A–B</source>
        <translation>Bolzenabstand Ausleger A–B</translation>
    </message>
    <message>
        <source>Bottoms / tools / rows</source>
        <translation>Pflugkörper / Werkzeuge / Reihen</translation>
    </message>
    <message>
        <source>Breakout chip thickness</source>
        <translation>Spandicke beim Losbrechen</translation>
    </message>
    <message>
        <source>Breakout cutting resistance</source>
        <translation>Schneidwiderstand beim Losbrechen</translation>
    </message>
    <message>
        <source>Bucket</source>
        <translation>Schaufel</translation>
    </message>
    <message>
        <source>Bucket acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Schaufel</translation>
    </message>
    <message>
        <source>Bucket angle at the shortest length</source>
        <translation>Löffelwinkel bei Mindestlänge</translation>
    </message>
    <message>
        <source>Bucket capacity</source>
        <translation>Schaufelinhalt</translation>
    </message>
    <message>
        <source>Bucket cylinder bore</source>
        <translation>Kolbendurchmesser Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder longest length</source>
        <translation>Maximallänge Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder moment arm</source>
        <translation>Hebelarm Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder rod</source>
        <translation>Stangendurchmesser Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder shortest length</source>
        <translation>Mindestlänge Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinders</source>
        <translation>Anzahl Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket length</source>
        <translation>Schaufellänge</translation>
    </message>
    <message>
        <source>Bucket mass</source>
        <translation>Schaufelmasse</translation>
    </message>
    <message>
        <source>Bucket width</source>
        <translation>Schaufelbreite</translation>
    </message>
    <message>
        <source>Bucket-to-arm angle at the shortest length</source>
        <translation>Winkel Schaufel–Hubarm bei Mindestlänge</translation>
    </message>
    <message>
        <source>Carriage and forks</source>
        <translation>Gabelträger und Gabeln</translation>
    </message>
    <message>
        <source>Carriage centre, u offset</source>
        <translation>Schwerpunkt Gabelträger, Versatz u</translation>
    </message>
    <message>
        <source>Carriage centre, w offset</source>
        <translation>Schwerpunkt Gabelträger, Versatz w</translation>
    </message>
    <message>
        <source>Cutting resistance, class 3</source>
        <translation>Schneidwiderstand, Bodenklasse 3</translation>
    </message>
    <message>
        <source>Cutting resistance, class 4</source>
        <translation>Schneidwiderstand, Bodenklasse 4</translation>
    </message>
    <message>
        <source>Cutting resistance, class 5</source>
        <translation>Schneidwiderstand, Bodenklasse 5</translation>
    </message>
    <message>
        <source>Drag area</source>
        <translation>Luftwiderstandsfläche</translation>
    </message>
    <message>
        <source>Drive type</source>
        <translation>Antriebsart</translation>
    </message>
    <message>
        <source>Driveline efficiency</source>
        <translation>Wirkungsgrad Antriebsstrang</translation>
    </message>
    <message>
        <source>Fill by penetration</source>
        <translation>Füllgrad durch Eindringen</translation>
    </message>
    <message>
        <source>Fill factor</source>
        <translation>Füllfaktor</translation>
    </message>
    <message>
        <source>Fork face ahead of the pivot</source>
        <translation>Gabelrücken vor dem Neigedrehpunkt</translation>
    </message>
    <message>
        <source>Grapple mass</source>
        <translation>Greifermasse</translation>
    </message>
    <message>
        <source>Hitch acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Hubwerk</translation>
    </message>
    <message>
        <source>Hitch ratio</source>
        <translation>Hubwerksübersetzung</translation>
    </message>
    <message>
        <source>Implement mass</source>
        <translation>Masse Anbaugerät</translation>
    </message>
    <message>
        <source>Inner mast</source>
        <translation>Innenmast</translation>
    </message>
    <message>
        <source>Inner mast centre, w offset</source>
        <translation>Schwerpunkt Innenmast, Versatz w</translation>
    </message>
    <message>
        <source>Lift acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Heben</translation>
    </message>
    <message>
        <source>Lift arm</source>
        <translation>Hubarm</translation>
    </message>
    <message>
        <source>Lift arm length</source>
        <translation>Hubarmlänge</translation>
    </message>
    <message>
        <source>Lift arm mass</source>
        <translation>Hubarmmasse</translation>
    </message>
    <message>
        <source>Lift cylinder angle γ₀</source>
        <translation>Hubzylinderwinkel γ₀</translation>
    </message>
    <message>
        <source>Lift cylinder arm pin from A</source>
        <translation>Hubzylinderbolzen am Hubarm, Abstand zu A</translation>
    </message>
    <message>
        <source>Lift cylinder bore</source>
        <translation>Kolbendurchmesser Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder frame pin from A</source>
        <translation>Hubzylinderbolzen am Rahmen, Abstand zu A</translation>
    </message>
    <message>
        <source>Lift cylinder longest length</source>
        <translation>Maximallänge Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder rod</source>
        <translation>Stangendurchmesser Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder sense</source>
        <translation>Wirkrichtung Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinder shortest length</source>
        <translation>Mindestlänge Hubzylinder</translation>
    </message>
    <message>
        <source>Lift cylinders</source>
        <translation>Anzahl Hubzylinder</translation>
    </message>
    <message>
        <source>Lift-arm pin above ground</source>
        <translation>Höhe Hubarmbolzen über Boden</translation>
    </message>
    <message>
        <source>Lifting speed, laden</source>
        <translation>Hubgeschwindigkeit mit Last</translation>
    </message>
    <message>
        <source>Load centre</source>
        <translation>Lastschwerpunktabstand</translation>
    </message>
    <message>
        <source>Load height</source>
        <translation>Lasthöhe</translation>
    </message>
    <message>
        <source>Loose density</source>
        <translation>Schüttdichte</translation>
    </message>
    <message>
        <source>Lowering speed</source>
        <translation>Senkgeschwindigkeit</translation>
    </message>
    <message>
        <source>Mast and chain efficiency</source>
        <translation>Wirkungsgrad Hubmast und Kette</translation>
    </message>
    <message>
        <source>Mast centre, u</source>
        <translation>Schwerpunkt Hubmast, u</translation>
    </message>
    <message>
        <source>Maximum pressure</source>
        <translation>Maximaldruck</translation>
    </message>
    <message>
        <source>Mounted implement</source>
        <translation>Anbaugerät</translation>
    </message>
    <message>
        <source>Operating mass</source>
        <translation>Einsatzgewicht</translation>
    </message>
    <message>
        <source>Operating mass (ballasted)</source>
        <translation>Einsatzgewicht (ballastiert)</translation>
    </message>
    <message>
        <source>Outer mast</source>
        <translation>Außenmast</translation>
    </message>
    <message>
        <source>Outer mast centre, w</source>
        <translation>Schwerpunkt Außenmast, w</translation>
    </message>
    <message>
        <source>PTO acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Zapfwelle</translation>
    </message>
    <message>
        <source>PTO driveline inertia</source>
        <translation>Trägheitsmoment Zapfwellenstrang</translation>
    </message>
    <message>
        <source>Penetration resistance, blasted rock</source>
        <translation>Eindringwiderstand, Sprengfels</translation>
    </message>
    <message>
        <source>Penetration resistance, gravel</source>
        <translation>Eindringwiderstand, Kies</translation>
    </message>
    <message>
        <source>Rated PTO speed</source>
        <translation>Zapfwellen-Nenndrehzahl</translation>
    </message>
    <message>
        <source>Rated capacity</source>
        <translation>Nenntragfähigkeit</translation>
    </message>
    <message>
        <source>Rated engine power</source>
        <translation>Motornennleistung</translation>
    </message>
    <message>
        <source>Rolling resistance</source>
        <translation>Rollwiderstand</translation>
    </message>
    <message>
        <source>Rolling resistance, crawler</source>
        <translation>Rollwiderstand, Raupenfahrwerk</translation>
    </message>
    <message>
        <source>Rolling resistance, field</source>
        <translation>Rollwiderstand, Feld</translation>
    </message>
    <message>
        <source>Rolling resistance, road</source>
        <translation>Rollwiderstand, Straße</translation>
    </message>
    <message>
        <source>Rolling resistance, wheeled</source>
        <translation>Rollwiderstand, Radfahrwerk</translation>
    </message>
    <message>
        <source>Rotating-mass factor</source>
        <translation>Drehmassenzuschlagsfaktor</translation>
    </message>
    <message>
        <source>Slew axis to boom foot</source>
        <translation>Abstand Drehachse–Auslegerfuß</translation>
    </message>
    <message>
        <source>Slewing-ring diameter</source>
        <translation>Drehkranzdurchmesser</translation>
    </message>
    <message>
        <source>Slewing-ring friction</source>
        <translation>Reibbeiwert Drehkranz</translation>
    </message>
    <message>
        <source>Swell factor</source>
        <translation>Auflockerungsfaktor</translation>
    </message>
    <message>
        <source>Swing</source>
        <translation>Drehwerk</translation>
    </message>
    <message>
        <source>Swing acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Drehwerk</translation>
    </message>
    <message>
        <source>Swing motor displacement</source>
        <translation>Schluckvolumen Drehwerksmotor</translation>
    </message>
    <message>
        <source>Swing torque limit</source>
        <translation>Grenzwert Drehwerksmoment</translation>
    </message>
    <message>
        <source>Tilt acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Neigen</translation>
    </message>
    <message>
        <source>Tilt cylinder bore</source>
        <translation>Kolbendurchmesser Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder longest length</source>
        <translation>Maximallänge Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder moment arm</source>
        <translation>Hebelarm Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder rod</source>
        <translation>Stangendurchmesser Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder shortest length</source>
        <translation>Mindestlänge Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinders</source>
        <translation>Anzahl Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt pivot height</source>
        <translation>Höhe Neigedrehpunkt</translation>
    </message>
    <message>
        <source>Travel</source>
        <translation>Fahren</translation>
    </message>
    <message>
        <source>Travel acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Fahren</translation>
    </message>
    <message>
        <source>Travel speed</source>
        <translation>Fahrgeschwindigkeit</translation>
    </message>
    <message>
        <source>Truck mass (with battery)</source>
        <translation>Eigengewicht (mit Batterie)</translation>
    </message>
    <message>
        <source>Undercarriage</source>
        <translation>Unterwagen</translation>
    </message>
    <message>
        <source>Upper structure centre of mass</source>
        <translation>Oberwagenschwerpunkt</translation>
    </message>
    <message>
        <source>Upper structure inertia</source>
        <translation>Trägheitsmoment Oberwagen</translation>
    </message>
    <message>
        <source>Upper structure mass</source>
        <translation>Oberwagenmasse</translation>
    </message>
    <message>
        <source>Upper-carriage blocks</source>
        <translation>Oberwagenblöcke</translation>
    </message>
    <message>
        <source>Working depth</source>
        <translation>Arbeitstiefe</translation>
    </message>
    <message>
        <source>Working width</source>
        <translation>Arbeitsbreite</translation>
    </message>
    <message>
        <source>Bucket</source>
        <comment>excavator</comment>
        <translation>Löffel</translation>
    </message>
    <message>
        <source>Bucket</source>
        <comment>wheel_loader</comment>
        <translation>Schaufel</translation>
    </message>
    <message>
        <source>Bucket acceleration limit</source>
        <comment>excavator</comment>
        <translation>Beschleunigungsgrenzwert Löffel</translation>
    </message>
    <message>
        <source>Bucket acceleration limit</source>
        <comment>wheel_loader</comment>
        <translation>Beschleunigungsgrenzwert Schaufel</translation>
    </message>
    <message>
        <source>Bucket angle at the shortest length</source>
        <comment>excavator</comment>
        <translation>Löffelwinkel bei Mindestlänge</translation>
    </message>
    <message>
        <source>Bucket capacity</source>
        <comment>excavator</comment>
        <translation>Löffelinhalt</translation>
    </message>
    <message>
        <source>Bucket capacity</source>
        <comment>wheel_loader</comment>
        <translation>Schaufelinhalt</translation>
    </message>
    <message>
        <source>Bucket cylinder bore</source>
        <comment>excavator</comment>
        <translation>Kolbendurchmesser Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder longest length</source>
        <comment>excavator</comment>
        <translation>Maximallänge Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder moment arm</source>
        <comment>excavator</comment>
        <translation>Hebelarm Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder rod</source>
        <comment>excavator</comment>
        <translation>Stangendurchmesser Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinder shortest length</source>
        <comment>excavator</comment>
        <translation>Mindestlänge Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket cylinders</source>
        <comment>excavator</comment>
        <translation>Anzahl Löffelzylinder</translation>
    </message>
    <message>
        <source>Bucket length</source>
        <comment>excavator</comment>
        <translation>Löffellänge</translation>
    </message>
    <message>
        <source>Bucket length</source>
        <comment>wheel_loader</comment>
        <translation>Schaufellänge</translation>
    </message>
    <message>
        <source>Bucket mass</source>
        <comment>excavator</comment>
        <translation>Löffelmasse</translation>
    </message>
    <message>
        <source>Bucket mass</source>
        <comment>wheel_loader</comment>
        <translation>Schaufelmasse</translation>
    </message>
    <message>
        <source>Bucket width</source>
        <comment>excavator</comment>
        <translation>Löffelbreite</translation>
    </message>
    <message>
        <source>Bucket width</source>
        <comment>wheel_loader</comment>
        <translation>Schaufelbreite</translation>
    </message>
    <message>
        <source>Bucket-to-arm angle at the shortest length</source>
        <comment>wheel_loader</comment>
        <translation>Winkel Schaufel–Hubarm bei Mindestlänge</translation>
    </message>
    <message>
        <source>Tilt acceleration limit</source>
        <comment>forklift</comment>
        <translation>Beschleunigungsgrenzwert Neigen</translation>
    </message>
    <message>
        <source>Tilt cylinder bore</source>
        <comment>forklift</comment>
        <translation>Kolbendurchmesser Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder bore</source>
        <comment>wheel_loader</comment>
        <translation>Kolbendurchmesser Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder longest length</source>
        <comment>wheel_loader</comment>
        <translation>Maximallänge Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder moment arm</source>
        <comment>forklift</comment>
        <translation>Hebelarm Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder moment arm</source>
        <comment>wheel_loader</comment>
        <translation>Hebelarm Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder rod</source>
        <comment>forklift</comment>
        <translation>Stangendurchmesser Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder rod</source>
        <comment>wheel_loader</comment>
        <translation>Stangendurchmesser Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinder shortest length</source>
        <comment>wheel_loader</comment>
        <translation>Mindestlänge Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt cylinders</source>
        <comment>forklift</comment>
        <translation>Anzahl Neigezylinder</translation>
    </message>
    <message>
        <source>Tilt cylinders</source>
        <comment>wheel_loader</comment>
        <translation>Anzahl Kippzylinder</translation>
    </message>
    <message>
        <source>Tilt pivot height</source>
        <comment>forklift</comment>
        <translation>Höhe Neigedrehpunkt</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>Hubwerk</translation>
    </message>
    <message>
        <source>Lift</source>
        <translation>Heben</translation>
    </message>
    <message>
        <source>Lift arm acceleration limit</source>
        <translation>Beschleunigungsgrenzwert Hubarm</translation>
    </message>
    <message>
        <source>PTO</source>
        <translation>Zapfwelle</translation>
    </message>
    <message>
        <source>Tilt</source>
        <translation>Neigen</translation>
    </message>
    <message>
        <source>Tilt</source>
        <comment>forklift</comment>
        <translation>Neigen</translation>
    </message>
</context>
<context>
    <name>MachineParameterGroup</name>
    <message>
        <source>Bucket</source>
        <translation>Schaufel</translation>
    </message>
    <message>
        <source>Cylinders</source>
        <translation>Zylinder</translation>
    </message>
    <message>
        <source>Default pose</source>
        <translation>Ausgangsstellung</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Antrieb</translation>
    </message>
    <message>
        <source>Geometry</source>
        <translation>Geometrie</translation>
    </message>
    <message>
        <source>Hitch</source>
        <translation>Hubwerk</translation>
    </message>
    <message>
        <source>Implement</source>
        <translation>Anbaugerät</translation>
    </message>
    <message>
        <source>Limits</source>
        <translation>Grenzen</translation>
    </message>
    <message>
        <source>Masses</source>
        <translation>Massen</translation>
    </message>
    <message>
        <source>Mast</source>
        <translation>Hubmast</translation>
    </message>
    <message>
        <source>PTO</source>
        <translation>Zapfwelle</translation>
    </message>
    <message>
        <source>Swing</source>
        <translation>Drehwerk</translation>
    </message>
    <message>
        <source>Upper carriage</source>
        <translation>Oberwagen</translation>
    </message>
    <message>
        <source>Bucket</source>
        <comment>excavator</comment>
        <translation>Löffel</translation>
    </message>
    <message>
        <source>Bucket</source>
        <comment>wheel_loader</comment>
        <translation>Schaufel</translation>
    </message>
</context>
<context>
    <name>MachineParameterHelp</name>
    <message>
        <source>+1 when extending the cylinder opens θ2, −1 when it closes it (arm in).</source>
        <translation>+1, wenn das Ausfahren des Zylinders θ2 öffnet, −1, wenn es θ2 schließt (Stiel einziehen).</translation>
    </message>
    <message>
        <source>+1 when extending the cylinder raises the arm (γ = γ₀ + s·θ1).</source>
        <translation>+1, wenn das Ausfahren des Zylinders den Hubarm hebt (γ = γ₀ + s·θ1).</translation>
    </message>
    <message>
        <source>+1 when extending the cylinder raises θ1, −1 otherwise (γ = γ₀ + s·θ1).</source>
        <translation>+1, wenn das Ausfahren des Zylinders θ1 vergrößert, sonst −1 (γ = γ₀ + s·θ1).</translation>
    </message>
    <message>
        <source>Acceleration limit of the joint for the motion profile (0 = no limit).</source>
        <translation>Beschleunigungsgrenzwert des Gelenks für das Bewegungsprofil (0 = keine Begrenzung).</translation>
    </message>
    <message>
        <source>Aerodynamic drag coefficient times frontal area.</source>
        <translation>Luftwiderstandsbeiwert mal Stirnfläche.</translation>
    </message>
    <message>
        <source>Arm from the boom tip D to the bucket hinge E.</source>
        <translation>Stiel von der Auslegerspitze D bis zum Löffelgelenk E.</translation>
    </message>
    <message>
        <source>Arm from the boom tip D to the tool point E (paper L_arm).</source>
        <translation>Stiel von der Auslegerspitze D bis zum Werkzeugpunkt E (Veröffentlichung: L_arm).</translation>
    </message>
    <message>
        <source>Boom chord from the foot pin A to the boom tip D (paper L_boom).</source>
        <translation>Sehnenlänge des Auslegers vom Fußbolzen A bis zur Auslegerspitze D (Veröffentlichung: L_boom).</translation>
    </message>
    <message>
        <source>Boom chord from the foot pin A to the boom tip D.</source>
        <translation>Sehnenlänge des Auslegers vom Fußbolzen A bis zur Auslegerspitze D.</translation>
    </message>
    <message>
        <source>Bucket angle θ3 at which the bucket cylinder is at l_min.</source>
        <translation>Löffelwinkel θ3, bei dem der Löffelzylinder die Länge l_min hat.</translation>
    </message>
    <message>
        <source>Bucket hinge E to the cutting edge T.</source>
        <translation>Vom Schaufelgelenk E bis zur Schneidkante T.</translation>
    </message>
    <message>
        <source>Carriage centre of mass at u = u_f + Δu_c.</source>
        <translation>Schwerpunkt des Gabelträgers bei u = u_f + Δu_c.</translation>
    </message>
    <message>
        <source>Carriage centre of mass at w = h + Δw_c − z_p.</source>
        <translation>Schwerpunkt des Gabelträgers bei w = h + Δw_c − z_p.</translation>
    </message>
    <message>
        <source>Centre of mass at E/2.</source>
        <translation>Schwerpunkt bei E/2.</translation>
    </message>
    <message>
        <source>Chip thickness during breakout.</source>
        <translation>Spandicke beim Losbrechen.</translation>
    </message>
    <message>
        <source>Constant signed moment arm about the tilt pivot: F = τ_β/ρ, v = ρ·β̇ (negative: the cylinders pull to tilt back).</source>
        <translation>Konstanter vorzeichenbehafteter Hebelarm um den Neigedrehpunkt: F = τ_β/ρ, v = ρ·β̇ (negativ: die Zylinder ziehen beim Rückneigen).</translation>
    </message>
    <message>
        <source>Constant signed moment arm of the tilt linkage: rod speed ρ_t·θ̇_rel with θ_rel = ψ − θ1 (positive: racking back extends the cylinder).</source>
        <translation>Konstanter vorzeichenbehafteter Hebelarm der Schaufelkinematik: Stangengeschwindigkeit ρ_t·θ̇_rel mit θ_rel = ψ − θ1 (positiv: Ankippen fährt den Zylinder aus).</translation>
    </message>
    <message>
        <source>Constant signed moment arm standing in for the bucket linkage: rod speed ρ·θ̇3 (negative: curling extends the cylinder).</source>
        <translation>Konstanter vorzeichenbehafteter Hebelarm als Ersatz für die Löffelkinematik: Stangengeschwindigkeit ρ·θ̇3 (negativ: Ankippen fährt den Zylinder aus).</translation>
    </message>
    <message>
        <source>Crawler on a firm site.</source>
        <translation>Raupenfahrwerk auf festem Untergrund.</translation>
    </message>
    <message>
        <source>Crawler or wheeled; chooses the rolling resistance of drive tasks that do not name their own.</source>
        <translation>Raupe (crawler) oder Mobil (wheeled); bestimmt den Rollwiderstand von Fahraufgaben, die keinen eigenen angeben.</translation>
    </message>
    <message>
        <source>Cylinder force 2·Q_h/η_m raising, 2·Q_h·η_m lowering.</source>
        <translation>Zylinderkraft 2·Q_h/η_m beim Heben, 2·Q_h·η_m beim Senken.</translation>
    </message>
    <message>
        <source>Default rolling-resistance coefficient of drive tasks.</source>
        <translation>Vorgabewert des Rollwiderstandsbeiwerts für Fahraufgaben.</translation>
    </message>
    <message>
        <source>Default rolling-resistance coefficient when a drive task gives no surface.</source>
        <translation>Vorgabewert des Rollwiderstandsbeiwerts, wenn eine Fahraufgabe keinen Untergrund angibt.</translation>
    </message>
    <message>
        <source>Density of the loose material in the pile.</source>
        <translation>Dichte des losen Materials im Haufwerk.</translation>
    </message>
    <message>
        <source>Density of the soil in place; m_max = V_b·f_fill·ρ_bank/s_w.</source>
        <translation>Dichte des gewachsenen Bodens; m_max = V_b·f_fill·ρ_bank/s_w.</translation>
    </message>
    <message>
        <source>Dig material &quot;blasted_rock&quot;.</source>
        <translation>Grabaufgaben (dig) mit Material &quot;blasted_rock&quot;.</translation>
    </message>
    <message>
        <source>Displacement per radian of the upper structure (motor and gear); sets the braking demand p_back·D_sw·|ψ̇|.</source>
        <translation>Schluckvolumen je Radiant Oberwagendrehung (Motor und Getriebe); bestimmt den Leistungsbedarf beim Bremsen p_back·D_sw·|ψ̇|.</translation>
    </message>
    <message>
        <source>Distance from the boom foot A to the cylinder&apos;s boom pin B.</source>
        <translation>Abstand vom Auslegerfuß A zum Zylinderbolzen B am Ausleger.</translation>
    </message>
    <message>
        <source>Distance of the arm cylinder&apos;s base pin on the boom from the boom tip D.</source>
        <translation>Abstand des Stielzylinder-Fußbolzens am Ausleger von der Auslegerspitze D.</translation>
    </message>
    <message>
        <source>Distance of the arm cylinder&apos;s pin on the arm from D.</source>
        <translation>Abstand des Stielzylinderbolzens am Stiel von D.</translation>
    </message>
    <message>
        <source>Distance of the cylinder&apos;s pin on the arm (lever) from D.</source>
        <translation>Abstand des Zylinderbolzens am Stiel (Hebel) von D.</translation>
    </message>
    <message>
        <source>Distance of the cylinder&apos;s pin on the boom from A.</source>
        <translation>Abstand des Zylinderbolzens am Ausleger von A.</translation>
    </message>
    <message>
        <source>Distance of the cylinder&apos;s pin on the boom from D.</source>
        <translation>Abstand des Zylinderbolzens am Ausleger von D.</translation>
    </message>
    <message>
        <source>Distance of the cylinder&apos;s pin on the front frame from A.</source>
        <translation>Abstand des Zylinderbolzens am Vorderwagen von A.</translation>
    </message>
    <message>
        <source>Distance of the cylinder&apos;s pin on the lift arm from A.</source>
        <translation>Abstand des Zylinderbolzens am Hubarm von A.</translation>
    </message>
    <message>
        <source>Distance of the cylinder&apos;s pin on the upper structure from A.</source>
        <translation>Abstand des Zylinderbolzens am Oberwagen von A.</translation>
    </message>
    <message>
        <source>Drive tasks with surface &quot;field&quot; (headland; S5).</source>
        <translation>Fahraufgaben mit Untergrund &quot;field&quot; (Vorgewende; S5).</translation>
    </message>
    <message>
        <source>Drive tasks with surface &quot;road&quot; (S5).</source>
        <translation>Fahraufgaben mit Untergrund &quot;road&quot; (S5).</translation>
    </message>
    <message>
        <source>Driven axles: 2WD, MFWD (mechanical front-wheel drive) or 4WD; with the surface it sets the tractive efficiency TE of field work.</source>
        <translation>Angetriebene Achsen: 2WD, MFWD (mechanischer Vorderradantrieb) oder 4WD; legt zusammen mit dem Untergrund den Traktionswirkungsgrad TE der Feldarbeit fest.</translation>
    </message>
    <message>
        <source>Empty bucket; with the payload a point mass at (E + T)/2.</source>
        <translation>Leere Schaufel; zusammen mit der Nutzlast eine Punktmasse bei (E + T)/2.</translation>
    </message>
    <message>
        <source>End of the stroke; the plan check warns above it.</source>
        <translation>Hubende; die Planprüfung warnt bei Überschreitung.</translation>
    </message>
    <message>
        <source>F_pen = K_p·b·(x − x_pile); dig material &quot;gravel&quot;.</source>
        <translation>F_pen = K_p·b·(x − x_pile); Grabaufgaben (dig) mit Material &quot;gravel&quot;.</translation>
    </message>
    <message>
        <source>F_t = k_c·b·h_bo while curling in the pile.</source>
        <translation>F_t = k_c·b·h_bo beim Ankippen im Haufwerk.</translation>
    </message>
    <message>
        <source>Fixed to the tilt pivot; enters the tilt torque only.</source>
        <translation>Am Neigedrehpunkt gelagert; geht nur in das Neigemoment ein.</translation>
    </message>
    <message>
        <source>For comparison with the peak total demand (not used by the mechanics).</source>
        <translation>Zum Vergleich mit dem Spitzenwert des gesamten Leistungsbedarfs (wird in der Mechanik nicht verwendet).</translation>
    </message>
    <message>
        <source>Fraction of m_max in the bucket after penetrating s_p.</source>
        <translation>Anteil von m_max in der Schaufel nach dem Eindringen um s_p.</translation>
    </message>
    <message>
        <source>Fraction of the capacity a pass fills.</source>
        <translation>Anteil des Löffelinhalts, der bei einem Grabvorgang gefüllt wird.</translation>
    </message>
    <message>
        <source>Frame, cab, engine and counterweight: one rigid block.</source>
        <translation>Rahmen, Fahrerhaus, Motor und Gegengewicht: ein starrer Block.</translation>
    </message>
    <message>
        <source>Friction coefficient of the slewing ring (0 disables bearing friction; paper ref. 24).</source>
        <translation>Reibbeiwert des Drehkranzes (0 schaltet die Lagerreibung ab; Veröffentlichung, Quelle 24).</translation>
    </message>
    <message>
        <source>Heaped capacity (SAE).</source>
        <translation>Gehäufter Inhalt (SAE).</translation>
    </message>
    <message>
        <source>Heaped capacity; m_max = V·ρ_loose.</source>
        <translation>Gehäufter Inhalt; m_max = V·ρ_loose.</translation>
    </message>
    <message>
        <source>Height of A above the ground (drawing).</source>
        <translation>Höhe von A über dem Boden (Zeichnung).</translation>
    </message>
    <message>
        <source>Height of A above the ground; the ground is the default digging surface (y = −h_A).</source>
        <translation>Höhe von A über dem Boden; der Boden ist die vorgegebene Grabebene (y = −h_A).</translation>
    </message>
    <message>
        <source>Height of the load; its centre of mass is at h + h_L/2.</source>
        <translation>Höhe der Last; ihr Schwerpunkt liegt bei h + h_L/2.</translation>
    </message>
    <message>
        <source>Height of the tilt pivot above the ground.</source>
        <translation>Höhe des Neigedrehpunkts über dem Boden.</translation>
    </message>
    <message>
        <source>Horizontal distance (mast coordinates) from the tilt pivot to the fork face.</source>
        <translation>Horizontaler Abstand (Mastkoordinaten) vom Neigedrehpunkt zum Gabelrücken.</translation>
    </message>
    <message>
        <source>Horizontal distance from the slew axis forward to A.</source>
        <translation>Horizontaler Abstand von der Drehachse nach vorn bis A.</translation>
    </message>
    <message>
        <source>Horizontal position from the slew axis (behind &lt; 0).</source>
        <translation>Horizontale Lage, bezogen auf die Drehachse (dahinter &lt; 0).</translation>
    </message>
    <message>
        <source>Horizontal position of the boom cylinder&apos;s base pin C relative to A (paper Eq. 10).</source>
        <translation>Horizontale Lage des Auslegerzylinder-Fußbolzens C relativ zu A (Veröffentlichung, Gl. 10).</translation>
    </message>
    <message>
        <source>Included angle between the two pins at A when θ1 = 0.</source>
        <translation>Eingeschlossener Winkel an A zwischen den beiden Bolzen bei θ1 = 0.</translation>
    </message>
    <message>
        <source>Included angle between the two pins at D when θ2 = 0.</source>
        <translation>Eingeschlossener Winkel an D zwischen den beiden Bolzen bei θ2 = 0.</translation>
    </message>
    <message>
        <source>Inertia at the PTO shaft when a pto task gives no J.</source>
        <translation>Trägheitsmoment an der Zapfwelle, wenn eine Zapfwellenaufgabe (pto) kein J angibt.</translation>
    </message>
    <message>
        <source>Inner and outer mast centres of mass at u = u_m.</source>
        <translation>Schwerpunkte von Innen- und Außenmast bei u = u_m.</translation>
    </message>
    <message>
        <source>Inner mast centre of mass at w = h/2 + Δw_im.</source>
        <translation>Schwerpunkt des Innenmasts bei w = h/2 + Δw_im.</translation>
    </message>
    <message>
        <source>Length at the angle below; l = l_min + ρ_t·(θ_rel − θ_rel,min).</source>
        <translation>Länge bei dem darunter angegebenen Winkel; l = l_min + ρ_t·(θ_rel − θ_rel,min).</translation>
    </message>
    <message>
        <source>Length at the angle below; l = l_min + ρ·(θ3 − θ3,min).</source>
        <translation>Länge bei dem darunter angegebenen Winkel; l = l_min + ρ·(θ3 − θ3,min).</translation>
    </message>
    <message>
        <source>Lift arm from the frame pin A to the bucket hinge E.</source>
        <translation>Hubarm vom Rahmenbolzen A bis zum Schaufelgelenk E.</translation>
    </message>
    <message>
        <source>Lift-cylinder force per unit of the implement&apos;s weight; the rod moves at ż/i_h.</source>
        <translation>Hubzylinderkraft je Einheit Gewichtskraft des Anbaugeräts; die Kolbenstange bewegt sich mit ż/i_h.</translation>
    </message>
    <message>
        <source>Load centre ahead of the fork face (rated capacity refers to it).</source>
        <translation>Lastschwerpunktabstand vor dem Gabelrücken (Bezugspunkt der Nenntragfähigkeit).</translation>
    </message>
    <message>
        <source>Loose volume per bank volume.</source>
        <translation>Lockervolumen je Festvolumen.</translation>
    </message>
    <message>
        <source>Mass of the mounted implement; carried by the hitch when the plan sets no load.</source>
        <translation>Masse des Anbaugeräts; wird vom Hubwerk getragen, wenn der Plan keine Last vorgibt.</translation>
    </message>
    <message>
        <source>Mass of the whole machine; the reference for scaling and for the drive.</source>
        <translation>Masse der gesamten Maschine; Bezugsgröße für die Skalierung und für den Fahrantrieb.</translation>
    </message>
    <message>
        <source>Mass of the whole machine; the reference for scaling and the mass the drive moves (plus the payload).</source>
        <translation>Masse der gesamten Maschine; Bezugsgröße für die Skalierung und die vom Fahrantrieb bewegte Masse (zuzüglich Nutzlast).</translation>
    </message>
    <message>
        <source>Moment of inertia of the upper structure about the slew axis.</source>
        <translation>Trägheitsmoment des Oberwagens um die Drehachse.</translation>
    </message>
    <message>
        <source>Number of arm cylinders acting in parallel.</source>
        <translation>Anzahl der parallel wirkenden Stielzylinder.</translation>
    </message>
    <message>
        <source>Number of boom cylinders acting in parallel.</source>
        <translation>Anzahl der parallel wirkenden Auslegerzylinder.</translation>
    </message>
    <message>
        <source>Number of bucket cylinders acting in parallel.</source>
        <translation>Anzahl der parallel wirkenden Löffelzylinder.</translation>
    </message>
    <message>
        <source>Number of lift cylinders acting in parallel.</source>
        <translation>Anzahl der parallel wirkenden Hubzylinder.</translation>
    </message>
    <message>
        <source>Number of plough bottoms, tools or rows.</source>
        <translation>Anzahl der Pflugkörper, Werkzeuge oder Reihen.</translation>
    </message>
    <message>
        <source>Number of tilt cylinders acting in parallel.</source>
        <translation>Anzahl der parallel wirkenden Neigezylinder.</translation>
    </message>
    <message>
        <source>Outer mast centre of mass at w = w_om.</source>
        <translation>Schwerpunkt des Außenmasts bei w = w_om.</translation>
    </message>
    <message>
        <source>Piston diameter of one arm cylinder.</source>
        <translation>Kolbendurchmesser eines Stielzylinders.</translation>
    </message>
    <message>
        <source>Piston diameter of one boom cylinder.</source>
        <translation>Kolbendurchmesser eines Auslegerzylinders.</translation>
    </message>
    <message>
        <source>Piston diameter of one bucket cylinder.</source>
        <translation>Kolbendurchmesser eines Löffelzylinders.</translation>
    </message>
    <message>
        <source>Piston diameter of one lift cylinder.</source>
        <translation>Kolbendurchmesser eines Hubzylinders.</translation>
    </message>
    <message>
        <source>Piston diameter of one tilt cylinder.</source>
        <translation>Kolbendurchmesser eines Neigezylinders.</translation>
    </message>
    <message>
        <source>Raceway diameter of the slewing ring (needed when μ &gt; 0).</source>
        <translation>Laufbahndurchmesser des Drehkranzes (erforderlich bei μ &gt; 0).</translation>
    </message>
    <message>
        <source>Rated lifting speed with load; a faster lift_raise is a plan-check warning.</source>
        <translation>Nenn-Hubgeschwindigkeit mit Last; ist eine Aufgabe lift_raise schneller, warnt die Planprüfung.</translation>
    </message>
    <message>
        <source>Rated load at the load centre c; a larger task load is a plan-check warning. Scales with the truck mass (machines.md S7).</source>
        <translation>Nennlast beim Lastschwerpunktabstand c; ist die Last einer Aufgabe größer, warnt die Planprüfung. Skaliert mit dem Eigengewicht des Staplers (machines.md S7).</translation>
    </message>
    <message>
        <source>Rated lowering speed; a faster lift_lower is a plan-check warning.</source>
        <translation>Nenn-Senkgeschwindigkeit; ist eine Aufgabe lift_lower schneller, warnt die Planprüfung.</translation>
    </message>
    <message>
        <source>Rated travel speed; a faster drive is a plan-check warning.</source>
        <translation>Nenn-Fahrgeschwindigkeit; ist eine Fahraufgabe (drive) schneller, warnt die Planprüfung.</translation>
    </message>
    <message>
        <source>Relief pressure; the plan check warns above it (0 = no check).</source>
        <translation>Einstelldruck des Druckbegrenzungsventils; die Planprüfung warnt bei Überschreitung (0 = keine Prüfung).</translation>
    </message>
    <message>
        <source>Rigid blocks that slew with the boom (frame, cab, counterweight): mass, length along the boom, width, and signed centre offset d from the slew axis (negative = behind). Inertia m·((l² + w²)/12 + d²).</source>
        <translation>Starre Blöcke, die mit dem Ausleger schwenken (Rahmen, Fahrerhaus, Gegengewicht): Masse, Länge in Auslegerrichtung, Breite und vorzeichenbehafteter Schwerpunktabstand d von der Drehachse (negativ = dahinter). Trägheitsmoment m·((l² + w²)/12 + d²).</translation>
    </message>
    <message>
        <source>Rises at ḣ/2 (two-stage mast, 2:1 chain).</source>
        <translation>Steigt mit ḣ/2 (zweistufiger Hubmast, Kettenübersetzung 2:1).</translation>
    </message>
    <message>
        <source>Rises with the forks at ḣ.</source>
        <translation>Steigt zusammen mit den Gabeln mit ḣ.</translation>
    </message>
    <message>
        <source>Rod diameter (&lt; bore); 0 = single-acting plunger.</source>
        <translation>Stangendurchmesser (&lt; Kolbendurchmesser); 0 = einfachwirkender Plungerzylinder.</translation>
    </message>
    <message>
        <source>Rod diameter of one arm cylinder (&lt; bore).</source>
        <translation>Stangendurchmesser eines Stielzylinders (&lt; Kolbendurchmesser).</translation>
    </message>
    <message>
        <source>Rod diameter of one boom cylinder (&lt; bore).</source>
        <translation>Stangendurchmesser eines Auslegerzylinders (&lt; Kolbendurchmesser).</translation>
    </message>
    <message>
        <source>Rod diameter of one bucket cylinder (&lt; bore).</source>
        <translation>Stangendurchmesser eines Löffelzylinders (&lt; Kolbendurchmesser).</translation>
    </message>
    <message>
        <source>Rod diameter of one lift cylinder (&lt; bore).</source>
        <translation>Stangendurchmesser eines Hubzylinders (&lt; Kolbendurchmesser).</translation>
    </message>
    <message>
        <source>Rod diameter of one tilt cylinder (&lt; bore).</source>
        <translation>Stangendurchmesser eines Neigezylinders (&lt; Kolbendurchmesser).</translation>
    </message>
    <message>
        <source>Rolling-resistance coefficient of drive and dig tasks that give no surface.</source>
        <translation>Rollwiderstandsbeiwert für Fahr- und Grabaufgaben ohne Angabe des Untergrunds.</translation>
    </message>
    <message>
        <source>Specific cutting resistance of soil class 3 (dig soil_class 3).</source>
        <translation>Spezifischer Schneidwiderstand der Bodenklasse 3 (Grabaufgabe dig mit soil_class 3).</translation>
    </message>
    <message>
        <source>Specific cutting resistance of soil class 4.</source>
        <translation>Spezifischer Schneidwiderstand der Bodenklasse 4.</translation>
    </message>
    <message>
        <source>Specific cutting resistance of soil class 5.</source>
        <translation>Spezifischer Schneidwiderstand der Bodenklasse 5.</translation>
    </message>
    <message>
        <source>Start of the stroke; the plan check warns below it.</source>
        <translation>Hubanfang; die Planprüfung warnt bei Unterschreitung.</translation>
    </message>
    <message>
        <source>The plan check warns when |swing torque| exceeds it.</source>
        <translation>Die Planprüfung warnt, wenn |Drehwerksmoment| diesen Wert überschreitet.</translation>
    </message>
    <message>
        <source>The plan check warns where the demand of drive, hitch and PTO together exceeds it.</source>
        <translation>Die Planprüfung warnt, wo der gemeinsame Leistungsbedarf von Fahrantrieb, Hubwerk und Zapfwelle diesen Wert überschreitet.</translation>
    </message>
    <message>
        <source>The plan check warns where the traction force exceeds μ_adh·m·g.</source>
        <translation>Die Planprüfung warnt, wo die Traktionskraft μ_adh·m·g überschreitet.</translation>
    </message>
    <message>
        <source>The tractor&apos;s own implement (machines.md Table 3.1 key); plough and till tasks use it, with its width, tools and depth, unless they name another.</source>
        <translation>Das eigene Anbaugerät des Traktors (Schlüssel aus machines.md, Tabelle 3.1); Pflug- und Bodenbearbeitungsaufgaben (plough, till) verwenden es mit seiner Breite, Werkzeuganzahl und Tiefe, sofern sie kein anderes angeben.</translation>
    </message>
    <message>
        <source>Tillage depth (implements with a depth term).</source>
        <translation>Bearbeitungstiefe (für Anbaugeräte mit Tiefenterm).</translation>
    </message>
    <message>
        <source>Tool at the arm tip E, a point mass together with the payload.</source>
        <translation>Werkzeug an der Stielspitze E; zusammen mit der Nutzlast eine Punktmasse.</translation>
    </message>
    <message>
        <source>Tractor with ballast; traction uses it plus the mounted implement (the payload).</source>
        <translation>Traktor mit Ballast; die Traktionsberechnung verwendet diese Masse zuzüglich des Anbaugeräts (als Nutzlast).</translation>
    </message>
    <message>
        <source>Truck without load; the drive moves it plus the load.</source>
        <translation>Stapler ohne Last; der Fahrantrieb bewegt ihn zuzüglich der Last.</translation>
    </message>
    <message>
        <source>Uniform bar, centre of mass at (D + E)/2.</source>
        <translation>Homogener Stab, Schwerpunkt bei (D + E)/2.</translation>
    </message>
    <message>
        <source>Uniform bar, centre of mass at D/2.</source>
        <translation>Homogener Stab, Schwerpunkt bei D/2.</translation>
    </message>
    <message>
        <source>Uniform bar, centre of mass at mid-length (paper m_arm).</source>
        <translation>Homogener Stab, Schwerpunkt in Längenmitte (Veröffentlichung: m_arm).</translation>
    </message>
    <message>
        <source>Uniform bar, centre of mass at mid-length (paper m_boom).</source>
        <translation>Homogener Stab, Schwerpunkt in Längenmitte (Veröffentlichung: m_boom).</translation>
    </message>
    <message>
        <source>Value of the joint when neither initial_pose nor a task sets it.</source>
        <translation>Wert des Gelenks, wenn weder initial_pose noch eine Aufgabe ihn vorgibt.</translation>
    </message>
    <message>
        <source>Vertical position of C relative to A, negative below A (paper Eq. 11).</source>
        <translation>Vertikale Lage von C relativ zu A, negativ unterhalb von A (Veröffentlichung, Gl. 11).</translation>
    </message>
    <message>
        <source>Wheels on road.</source>
        <translation>Radfahrwerk auf der Straße.</translation>
    </message>
    <message>
        <source>Wheels or tracks (drawing and reports; the rotating-mass factor δ is its own parameter, usually 1.05 for wheels and 1.10 for tracks).</source>
        <translation>Räder (wheels) oder Raupen (tracks) – für Zeichnung und Berichte; der Drehmassenzuschlagsfaktor δ ist ein eigener Parameter, üblicherweise 1,05 für Räder und 1,10 für Raupen.</translation>
    </message>
    <message>
        <source>Working width of the mounted implement; scales with the operating mass (machines.md S7).</source>
        <translation>Arbeitsbreite des Anbaugeräts; skaliert mit dem Einsatzgewicht (machines.md S7).</translation>
    </message>
    <message>
        <source>direct: arm pin beyond the boom tip (angle B&apos;DC&apos; = θ2, material handler); lever: arm pin on a lever behind the boom tip (angle 180° − θ2, forwarder).</source>
        <translation>direct: Zylinderbolzen am Stiel jenseits der Auslegerspitze (Winkel B&apos;DC&apos; = θ2, Umschlagmaschine); lever: Zylinderbolzen an einem Hebel des Stiels hinter der Auslegerspitze (Winkel 180° − θ2, Forwarder).</translation>
    </message>
    <message>
        <source>θ_rel = ψ − θ1 at which the tilt cylinder is at l_min.</source>
        <translation>θ_rel = ψ − θ1, bei dem der Neigezylinder die Länge l_min hat.</translation>
    </message>
    <message>
        <source>ω_n = π·n_n/30; P_ss applies at it.</source>
        <translation>ω_n = π·n_n/30; P_ss gilt bei dieser Drehzahl.</translation>
    </message>
    <message>
        <source>Cutting width of the bucket (cutting, penetration and breakout).</source>
        <translation>Schneidbreite von Löffel bzw. Schaufel (Schneiden, Eindringen und Losbrechen).</translation>
    </message>
    <message>
        <source>Displacement per radian of the upper carriage (motor and gear): the flow the swing takes from the hydraulic supply (powertrain.md §1.1).</source>
        <translation>Schluckvolumen je Radiant Oberwagendrehung (Motor und Getriebe): der Volumenstrom, den das Drehwerk aus der Hydraulikversorgung entnimmt (powertrain.md §1.1).</translation>
    </message>
    <message>
        <source>From the traction power at the wheels or tracks to the drive&apos;s demand.</source>
        <translation>Von der Zugleistung an Rädern oder Ketten bis zum Leistungsbedarf des Fahrantriebs.</translation>
    </message>
    <message>
        <source>Pressure held in the filling chamber (or at the swing motor) while a load drives the actuator (paper: 2.5 bar).</source>
        <translation>Druck in der sich füllenden Kammer (oder am Drehwerksmotor), während die Last den Antrieb treibt (Paper: 2,5 bar).</translation>
    </message>
    <message>
        <source>The wheels, tracks and driveline that spin up with the machine (about 1.05 on wheels, 1.10 on tracks).</source>
        <translation>Räder, Ketten und Antriebsstrang, die mit der Maschine beschleunigt werden (etwa 1,05 bei Rädern, 1,10 bei Ketten).</translation>
    </message>
</context>
<context>
    <name>MachineType</name>
    <message>
        <source>Counterbalance forklift</source>
        <translation>Gegengewichtsstapler</translation>
    </message>
    <message>
        <source>Excavator</source>
        <translation>Bagger</translation>
    </message>
    <message>
        <source>Forest forwarder</source>
        <translation>Forwarder</translation>
    </message>
    <message>
        <source>Material handler</source>
        <translation>Umschlagmaschine</translation>
    </message>
    <message>
        <source>Tractor</source>
        <translation>Traktor</translation>
    </message>
    <message>
        <source>Wheel loader</source>
        <translation>Radlader</translation>
    </message>
</context>
<context>
    <name>MachineVariant</name>
    <message>
        <source>battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>crawler</source>
        <translation>Raupe</translation>
    </message>
    <message>
        <source>diesel</source>
        <translation>Diesel</translation>
    </message>
    <message>
        <source>wheeled</source>
        <translation>Mobil</translation>
    </message>
</context>
<context>
    <name>Measurements</name>
    <message>
        <source>channels.%1: the plan has no such channel</source>
        <translation>channels.%1: der Plan hat keinen solchen Kanal</translation>
    </message>
    <message>
        <source>--align: %1 is not a mapped channel%2</source>
        <translation>--align: %1 ist kein zugeordneter Kanal%2</translation>
    </message>
    <message>
        <source>%1: no lag in ±%2 s gives a correlation (the channel is constant or the log and the plan do not overlap)</source>
        <translation>%1: kein Versatz in ±%2 s ergibt eine Korrelation (der Kanal ist konstant, oder Messung und Plan überlappen nicht)</translation>
    </message>
    <message>
        <source>the log and the plan do not overlap at a lag of %1 s</source>
        <translation>Messung und Plan überlappen bei einem Versatz von %1 s nicht</translation>
    </message>
    <message>
        <source>must be a JSON object</source>
        <translation>muss ein JSON-Objekt sein</translation>
    </message>
    <message>
        <source>unknown key%1</source>
        <translation>unbekannter Schlüssel%1</translation>
    </message>
    <message>
        <source>must be &quot;lpg-log-map&quot;</source>
        <translation>muss „lpg-log-map“ sein</translation>
    </message>
    <message>
        <source>must be 1</source>
        <translation>muss 1 sein</translation>
    </message>
    <message>
        <source>must be &quot;auto&quot;, &quot;,&quot;, &quot;;&quot; or &quot;tab&quot;, got %1</source>
        <translation>muss „auto“, „,“, „;“ oder „tab“ sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be &quot;auto&quot;, &quot;.&quot; or &quot;,&quot;, got %1</source>
        <translation>muss „auto“, „.“ oder „,“ sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be an object {&quot;column&quot;: …, &quot;unit&quot;: &quot;s&quot;}</source>
        <translation>muss ein Objekt {&quot;column&quot;: …, &quot;unit&quot;: &quot;s&quot;} sein</translation>
    </message>
    <message>
        <source>must name the time column</source>
        <translation>muss die Zeitspalte nennen</translation>
    </message>
    <message>
        <source>must be &quot;s&quot;, &quot;ms&quot; or &quot;iso8601&quot;, got %1</source>
        <translation>muss „s“, „ms“ oder „iso8601“ sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be a non-empty object {&quot;&lt;LPG channel&gt;&quot;: {&quot;column&quot;: …, &quot;unit&quot;: …}}</source>
        <translation>muss ein nicht leeres Objekt {&quot;&lt;LPG-Kanal&gt;&quot;: {&quot;column&quot;: …, &quot;unit&quot;: …}} sein</translation>
    </message>
    <message>
        <source>must be an object</source>
        <translation>muss ein Objekt sein</translation>
    </message>
    <message>
        <source>must name a log column</source>
        <translation>muss eine Spalte der Messung nennen</translation>
    </message>
    <message>
        <source>give either &quot;unit&quot; or &quot;scale&quot;/&quot;offset&quot;</source>
        <translation>entweder „unit“ oder „scale“/„offset“ angeben</translation>
    </message>
    <message>
        <source>unknown unit %1</source>
        <translation>unbekannte Einheit %1</translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation>muss eine Zahl sein, ist aber %1</translation>
    </message>
    <message>
        <source>is not a channel of this machine (the keys are LPG&apos;s CSV column names, e.g. boom_angle_deg)</source>
        <translation>ist kein Kanal dieser Maschine (die Schlüssel sind LPGs CSV-Spaltennamen, z. B. boom_angle_deg)</translation>
    </message>
    <message>
        <source>%1 does not fit the channel, whose unit is %2</source>
        <translation>%1 passt nicht zum Kanal, dessen Einheit %2 ist</translation>
    </message>
    <message>
        <source>%1: cannot be read</source>
        <translation>%1: kann nicht gelesen werden</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1: die Datei ist leer</translation>
    </message>
    <message>
        <source>line %1</source>
        <translation>Zeile %1</translation>
    </message>
    <message>
        <source>column &quot;%1&quot;</source>
        <translation>Spalte „%1“</translation>
    </message>
    <message>
        <source>%1 names a column the log does not have%2</source>
        <translation>%1 nennt eine Spalte, die die Messung nicht hat%2</translation>
    </message>
    <message>
        <source>the row has %1 columns, the header %2</source>
        <translation>die Zeile hat %1 Spalten, die Kopfzeile %2</translation>
    </message>
    <message>
        <source>%1 is not an ISO 8601 time (2026-05-04T10:00:00.125Z)</source>
        <translation>%1 ist keine ISO-8601-Zeit (2026-05-04T10:00:00.125Z)</translation>
    </message>
    <message>
        <source>the time %1 is not a number</source>
        <translation>die Zeit %1 ist keine Zahl</translation>
    </message>
    <message>
        <source>the time does not increase (%1 s after %2 s)</source>
        <translation>die Zeit steigt nicht (%1 s nach %2 s)</translation>
    </message>
    <message>
        <source>%1 is not a number</source>
        <translation>%1 ist keine Zahl</translation>
    </message>
    <message>
        <source>the log has fewer than two data rows</source>
        <translation>die Messung hat weniger als zwei Datenzeilen</translation>
    </message>
    <message>
        <source>Derived from %1</source>
        <translation>Abgeleitet aus %1</translation>
    </message>
    <message>
        <source>no payload_kg channel is mapped: every task&apos;s load is 0</source>
        <translation>kein payload_kg-Kanal zugeordnet: die Last jeder Aufgabe ist 0</translation>
    </message>
</context>
<context>
    <name>Mechanics</name>
    <message>
        <source>the %1 cylinder&apos;s moment arm vanishes (%2 m): the cylinder line passes through its joint and the force would be infinite</source>
        <translation>der Hebelarm des Zylinders %1 verschwindet (%2 m): die Zylinderachse verläuft durch das Gelenk, die Kraft würde unendlich groß</translation>
    </message>
    <message>
        <source>&quot;dynamics&quot;: &quot;rigid_body&quot; is not available for the %1; its joint torques are quasi-static</source>
        <translation>&quot;dynamics&quot;: &quot;rigid_body&quot; ist für %1 nicht verfügbar; die Gelenkmomente werden quasistatisch berechnet</translation>
    </message>
</context>
<context>
    <name>Messages</name>
    <message>
        <source>info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>adjusted</source>
        <translation>angepasst</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>task %1 (%2)</source>
        <translation>Aufgabe %1 (%2)</translation>
    </message>
    <message>
        <source> (did you mean &quot;%1&quot;?)</source>
        <translation> (meinten Sie &quot;%1&quot;?)</translation>
    </message>
</context>
<context>
    <name>Plan</name>
    <message>
        <source>the sample interval must be in [0.0001, 1] s, got %1</source>
        <translation>das Abtastintervall muss in [0.0001, 1] s liegen, ist aber %1</translation>
    </message>
    <message>
        <source>the number of cycles must be in [1, 1000000], got %1</source>
        <translation>die Anzahl der Zyklen muss in [1, 1000000] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>dig needs the soil: give &quot;soil_class&quot; (3, 4 or 5) or &quot;k_c&quot; [kPa]</source>
        <translation>dig benötigt Bodenangaben: &quot;soil_class&quot; (3, 4 oder 5) oder &quot;k_c&quot; [kPa] angeben</translation>
    </message>
    <message>
        <source>&quot;soil_class&quot; must be 3, 4 or 5, got %1</source>
        <translation>&quot;soil_class&quot; muss 3, 4 oder 5 sein, ist aber %1</translation>
    </message>
    <message>
        <source>both &quot;soil_class&quot; and &quot;k_c&quot; are given; k_c = %1 kPa is used</source>
        <translation>&quot;soil_class&quot; und &quot;k_c&quot; sind beide angegeben; k_c = %1 kPa wird verwendet</translation>
    </message>
    <message>
        <source>&quot;cut_depth&quot; %1 m is more than the bucket length L_bucket (%2 m)</source>
        <translation>&quot;cut_depth&quot; %1 m ist größer als die Löffellänge L_bucket (%2 m)</translation>
    </message>
    <message>
        <source>bucket_dump does not move the bucket; the payload is emptied at once</source>
        <translation>bucket_dump bewegt den Löffel nicht; die Nutzlast wird sofort entleert</translation>
    </message>
    <message>
        <source>&quot;load&quot; %1 kg is far above the bucket&apos;s capacity (m_max = %2 kg)</source>
        <translation>&quot;load&quot; %1 kg liegt weit über der maximalen Nutzlast (m_max = %2 kg)</translation>
    </message>
    <message>
        <source>dig needs the penetration &quot;s_p&quot; [m] (the pile face is at value_fin − s_p)</source>
        <translation>dig benötigt die Eindringtiefe &quot;s_p&quot; [m] (die Haufwerksfront liegt bei value_fin − s_p)</translation>
    </message>
    <message>
        <source>&quot;s_p&quot; %1 m is longer than the travel (%2 m): the machine starts inside the pile</source>
        <translation>&quot;s_p&quot; %1 m ist größer als der Fahrweg (%2 m): die Maschine startet im Haufwerk</translation>
    </message>
    <message>
        <source>both &quot;K_p&quot; and &quot;material&quot; are given; K_p is used</source>
        <translation>&quot;K_p&quot; und &quot;material&quot; sind beide angegeben; K_p wird verwendet</translation>
    </message>
    <message>
        <source>&quot;%1&quot; only acts with &quot;in_pile&quot;: true; it is ignored</source>
        <translation>&quot;%1&quot; wirkt nur bei &quot;in_pile&quot;: true und wird ignoriert</translation>
    </message>
    <message>
        <source>%1 does not move the bucket; the payload changes at once</source>
        <translation>%1 bewegt die Schaufel nicht; die Nutzlast ändert sich sofort</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is missing</source>
        <translation>&quot;%1&quot; fehlt</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be &gt; 0 %2, got %3</source>
        <translation>&quot;%1&quot; muss &gt; 0 %2 sein, ist aber %3</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be at most 1e7 %2, got %3</source>
        <translation>&quot;%1&quot; darf höchstens 1e7 %2 betragen, ist aber %3</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a finite number of at most 1e7 in size, got %2</source>
        <translation>&quot;%1&quot; muss eine endliche Zahl mit einem Betrag von höchstens 1e7 sein, ist aber %2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a parameter of %2</source>
        <translation>&quot;%1&quot; ist kein Parameter von %2</translation>
    </message>
    <message>
        <source>&quot;sample_interval_s&quot; must be in [0.0001, 1] s, got %1</source>
        <translation>&quot;sample_interval_s&quot; muss in [0.0001, 1] s liegen, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;default_ramp&quot; must be in (0, 0.5], got %1</source>
        <translation>&quot;default_ramp&quot; muss in (0, 0.5] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;cycle_repeats&quot; must be a whole number in [1, 1000000], got %1</source>
        <translation>&quot;cycle_repeats&quot; muss eine ganze Zahl in [1, 1000000] sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;task_list&quot; is empty: add at least one task</source>
        <translation>&quot;task_list&quot; ist leer: mindestens eine Aufgabe hinzufügen</translation>
    </message>
    <message>
        <source>the plan has %1 tasks; at most %2 are supported</source>
        <translation>der Plan hat %1 Aufgaben; unterstützt werden höchstens %2</translation>
    </message>
    <message>
        <source>the plan has no valid machine</source>
        <translation>der Plan hat keine gültige Maschine</translation>
    </message>
    <message>
        <source>initial_pose: &quot;%1&quot; is not a joint of the %2%3 (joints: %4)</source>
        <translation>initial_pose: &quot;%1&quot; ist kein Gelenk des Maschinentyps %2%3 (Gelenke: %4)</translation>
    </message>
    <message>
        <source>initial_pose &quot;%1&quot; must be finite, got %2</source>
        <translation>initial_pose &quot;%1&quot; muss endlich sein, ist aber %2</translation>
    </message>
    <message>
        <source>unknown task &quot;%1&quot; for the %2%3</source>
        <translation>unbekannte Aufgabe &quot;%1&quot; für den Maschinentyp %2%3</translation>
    </message>
    <message>
        <source>&quot;task_repeats&quot; must be ≥ 1, got %1</source>
        <translation>&quot;task_repeats&quot; muss ≥ 1 sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;time_ini&quot; must be a start time ≥ 0 s, got %1</source>
        <translation>&quot;time_ini&quot; muss eine Startzeit ≥ 0 s sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;load&quot; must be a mass in [0, 1e7] kg, got %1</source>
        <translation>&quot;load&quot; muss eine Masse in [0, 1e7] kg sein, ist aber %1</translation>
    </message>
    <message>
        <source>give both &quot;value_ini&quot; and &quot;value_fin&quot;, or neither (then the distance is velocity_max·duration·(1 − ramp))</source>
        <translation>&quot;value_ini&quot; und &quot;value_fin&quot; entweder beide angeben oder keinen von beiden (dann ist der Weg velocity_max·duration·(1 − ramp))</translation>
    </message>
    <message>
        <source>&quot;ramp %&quot; must be in (0, 0.5], got %1</source>
        <translation>&quot;ramp %&quot; muss in (0, 0.5] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>%1 from %2 %3 to %4 %3 moves the other way; the values decide the direction</source>
        <translation>%1 von %2 %3 auf %4 %3 verläuft in Gegenrichtung; die Werte bestimmen die Richtung</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a number [deg]</source>
        <translation>&quot;%1&quot; muss eine Zahl [deg] sein</translation>
    </message>
    <message>
        <source>unknown parameter &quot;%1&quot;%2</source>
        <translation>unbekannter Parameter &quot;%1&quot;%2</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a number</source>
        <translation>&quot;%1&quot; muss eine Zahl sein</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be in %2 %3, got %4</source>
        <translation>&quot;%1&quot; muss in %2 %3 liegen, ist aber %4</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a string</source>
        <translation>&quot;%1&quot; muss eine Zeichenkette sein</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be one of %2, got &quot;%3&quot;%4</source>
        <translation>&quot;%1&quot; muss einer der Werte %2 sein, ist aber &quot;%3&quot;%4</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be true or false</source>
        <translation>&quot;%1&quot; muss true oder false sein</translation>
    </message>
    <message>
        <source>a task must be an object {&quot;task&quot;: …, &quot;params&quot;: {…}}, got %1</source>
        <translation>eine Aufgabe muss ein Objekt {&quot;task&quot;: …, &quot;params&quot;: {…}} sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;task&quot; (the task name) is missing</source>
        <translation>&quot;task&quot; (der Aufgabenname) fehlt</translation>
    </message>
    <message>
        <source>&quot;task&quot; must be a string, got %1</source>
        <translation>&quot;task&quot; muss eine Zeichenkette sein, ist aber %1</translation>
    </message>
    <message>
        <source>unknown key &quot;%1&quot;%2 (a task has &quot;task&quot;, &quot;task_repeats&quot; and &quot;params&quot;)</source>
        <translation>unbekannter Schlüssel &quot;%1&quot;%2 (eine Aufgabe hat &quot;task&quot;, &quot;task_repeats&quot; und &quot;params&quot;)</translation>
    </message>
    <message>
        <source>&quot;task_repeats&quot; must be a whole number, got %1</source>
        <translation>&quot;task_repeats&quot; muss eine ganze Zahl sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;task_repeats&quot; must be a whole number in [1, 1000000], got %1</source>
        <translation>&quot;task_repeats&quot; muss eine ganze Zahl in [1, 1000000] sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;params&quot; is missing</source>
        <translation>&quot;params&quot; fehlt</translation>
    </message>
    <message>
        <source>&quot;params&quot; must be an object, got %1</source>
        <translation>&quot;params&quot; muss ein Objekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a number, got %2</source>
        <translation>&quot;%1&quot; muss eine Zahl sein, ist aber %2</translation>
    </message>
    <message>
        <source>&quot;time_ini&quot; must be a start time [s], &quot;append&quot; or &quot;simultan&quot;, got %1</source>
        <translation>&quot;time_ini&quot; muss eine Startzeit [s], &quot;append&quot; oder &quot;simultan&quot; sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be a number, a string or a boolean, got %2</source>
        <translation>&quot;%1&quot; muss eine Zahl, eine Zeichenkette oder ein Wahrheitswert sein, ist aber %2</translation>
    </message>
    <message>
        <source>a plan must be a JSON object, got %1</source>
        <translation>ein Plan muss ein JSON-Objekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>no &quot;format&quot; key: read as an lpg-plan, version 1</source>
        <translation>kein Schlüssel &quot;format&quot;: als lpg-plan, Version 1 gelesen</translation>
    </message>
    <message>
        <source>not an LPG plan: &quot;format&quot; must be &quot;lpg-plan&quot;, got %1</source>
        <translation>kein LPG-Plan: &quot;format&quot; muss &quot;lpg-plan&quot; sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;version&quot; must be a whole number, got %1</source>
        <translation>&quot;version&quot; muss eine ganze Zahl sein, ist aber %1</translation>
    </message>
    <message>
        <source>the plan was written by a newer LPG (format version %1); this LPG reads version %2</source>
        <translation>der Plan wurde von einer neueren LPG-Version geschrieben (Formatversion %1); diese LPG-Version liest Version %2</translation>
    </message>
    <message>
        <source>&quot;version&quot; must be 1, got %1</source>
        <translation>&quot;version&quot; muss 1 sein, ist aber %1</translation>
    </message>
    <message>
        <source>unknown key &quot;%1&quot; in the plan%2</source>
        <translation>unbekannter Schlüssel &quot;%1&quot; im Plan%2</translation>
    </message>
    <message>
        <source>&quot;name&quot; must be a string, got %1</source>
        <translation>&quot;name&quot; muss eine Zeichenkette sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;dynamics&quot; must be &quot;quasi_static&quot; or &quot;rigid_body&quot;, got %1</source>
        <translation>&quot;dynamics&quot; muss &quot;quasi_static&quot; oder &quot;rigid_body&quot; sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;initial_pose&quot; must be an object {&quot;boom&quot;: 70, …}, got %1</source>
        <translation>&quot;initial_pose&quot; muss ein Objekt {&quot;boom&quot;: 70, …} sein, ist aber %1</translation>
    </message>
    <message>
        <source>initial_pose &quot;%1&quot; must be a number, got %2</source>
        <translation>initial_pose &quot;%1&quot; muss eine Zahl sein, ist aber %2</translation>
    </message>
    <message>
        <source>&quot;machine&quot; is missing: name a preset, e.g. &quot;machine&quot;: {&quot;preset&quot;: &quot;material_handler_35t&quot;}</source>
        <translation>&quot;machine&quot; fehlt: eine Vorlage angeben, z. B. &quot;machine&quot;: {&quot;preset&quot;: &quot;material_handler_35t&quot;}</translation>
    </message>
    <message>
        <source>&quot;task_list&quot; is missing</source>
        <translation>&quot;task_list&quot; fehlt</translation>
    </message>
    <message>
        <source>&quot;task_list&quot; must be a list of tasks, got %1</source>
        <translation>&quot;task_list&quot; muss eine Liste von Aufgaben sein, ist aber %1</translation>
    </message>
    <message>
        <source>listing: %1</source>
        <translation>Listing: %1</translation>
    </message>
    <message>
        <source>listing: expected a list of task dicts (task_list = [ {&apos;task&apos;: …, &apos;params&apos;: {…}}, … ]), got %1</source>
        <translation>Listing: erwartet wird eine Liste von Aufgaben-Dicts (task_list = [ {&apos;task&apos;: …, &apos;params&apos;: {…}}, … ]), gefunden: %1</translation>
    </message>
    <message>
        <source>listing: entry %1 must be a task dict {&apos;task&apos;: …, &apos;params&apos;: {…}}, got %2</source>
        <translation>Listing: Eintrag %1 muss ein Aufgaben-Dict {&apos;task&apos;: …, &apos;params&apos;: {…}} sein, ist aber %2</translation>
    </message>
    <message>
        <source>&quot;powertrain&quot; must be an object {&quot;supply&quot;: …, &quot;drive&quot;: …}, got %1</source>
        <translation>„powertrain“ muss ein Objekt {&quot;supply&quot;: …, &quot;drive&quot;: …} sein, ist aber %1</translation>
    </message>
    <message>
        <source>&quot;compare&quot; must be a list of variant objects, got %1</source>
        <translation>„compare“ muss eine Liste von Variantenobjekten sein, ist aber %1</translation>
    </message>
</context>
<context>
    <name>Powertrain</name>
    <message>
        <source>variant %1: the battery runs empty after %2 h of the %3 h shift (state of charge %4 % at its end)</source>
        <translation>Variante %1: Die Batterie ist nach %2 h der Schicht von %3 h leer (Ladezustand %4 % an ihrem Ende)</translation>
    </message>
    <message>
        <source>variant %1: at t = %2 s: %3 (%4 samples)</source>
        <translation>Variante %1: bei t = %2 s: %3 (%4 Abtastwerte)</translation>
    </message>
    <message>
        <source>the flow demand exceeds the unit (%1 of its rating)</source>
        <translation>der Volumenstrombedarf übersteigt die Einheit (%1 ihrer Nenngröße)</translation>
    </message>
    <message>
        <source>flow saturated: the actuators need %1 × the pump&apos;s flow</source>
        <translation>Volumenstrom gesättigt: Die Verbraucher brauchen das %1-Fache des Pumpenstroms</translation>
    </message>
    <message>
        <source>the engine is overloaded at %1 kW (lug curve)</source>
        <translation>der Motor ist bei %1 kW überlastet (Volllastkurve)</translation>
    </message>
    <message>
        <source>an e-machine runs above its rating (%1 kW)</source>
        <translation>eine E-Maschine läuft über ihrer Nennleistung (%1 kW)</translation>
    </message>
    <message>
        <source>the battery&apos;s C-rate %1 exceeds its peak limit %2</source>
        <translation>die C-Rate %1 der Batterie übersteigt ihre Spitzengrenze %2</translation>
    </message>
    <message>
        <source>the battery runs empty (state of charge %1 %)</source>
        <translation>die Batterie ist leer (Ladezustand %1 %)</translation>
    </message>
    <message>
        <source>variant %1: the battery&apos;s 60 s mean C-rate %2 exceeds its continuous limit %3</source>
        <translation>Variante %1: Die 60-s-Mittelwert-C-Rate %2 der Batterie übersteigt ihre Dauergrenze %3</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>must be a non-empty string</source>
        <translation>muss eine nicht leere Zeichenkette sein</translation>
    </message>
    <message>
        <source>must be true or false</source>
        <translation>muss true oder false sein</translation>
    </message>
    <message>
        <source>unknown key</source>
        <translation>unbekannter Schlüssel</translation>
    </message>
    <message>
        <source>must be one of %1, got %2</source>
        <translation>muss eines von %1 sein, ist aber %2</translation>
    </message>
    <message>
        <source>must be a number [%1], got %2</source>
        <translation>muss eine Zahl [%1] sein, ist aber %2</translation>
    </message>
    <message>
        <source> (or &quot;auto&quot;)</source>
        <translation> (oder &quot;auto&quot;)</translation>
    </message>
    <message>
        <source>must be in %1 %2, got %3</source>
        <translation>muss in %1 %2 liegen, ist aber %3</translation>
    </message>
    <message>
        <source>must be an object, got %1</source>
        <translation>muss ein Objekt sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be the id of a powertrain preset</source>
        <translation>muss die ID einer Antriebsstrang-Vorlage sein</translation>
    </message>
    <message>
        <source>no powertrain preset &quot;%1&quot;%2</source>
        <translation>keine Antriebsstrang-Vorlage „%1“%2</translation>
    </message>
    <message>
        <source>must be a list of variant objects {&quot;id&quot;: …}</source>
        <translation>muss eine Liste von Variantenobjekten {&quot;id&quot;: …} sein</translation>
    </message>
    <message>
        <source>every variant needs an &quot;id&quot;</source>
        <translation>jede Variante braucht eine „id“</translation>
    </message>
    <message>
        <source>the variant id &quot;%1&quot; is used twice</source>
        <translation>die Varianten-ID „%1“ kommt zweimal vor</translation>
    </message>
    <message>
        <source>--powertrain &quot;%1&quot;: give SUPPLY:DRIVE with SUPPLY one of %2 and DRIVE one of %3, a variant file, or none</source>
        <translation>--powertrain „%1“: Geben Sie SUPPLY:DRIVE an (SUPPLY eines von %2, DRIVE eines von %3), eine Variantendatei oder none</translation>
    </message>
    <message>
        <source>electro_hydraulic needs a DC bus: use the drive diesel_electric, battery, grid or fuel_cell, not %1</source>
        <translation>electro_hydraulic braucht einen Gleichspannungs-Zwischenkreis: Wählen Sie den Antrieb diesel_electric, battery, grid oder fuel_cell, nicht %1</translation>
    </message>
    <message>
        <source>the %1 motor has no displacement: set the machine&apos;s swing motor displacement (m³/rad) to supply it</source>
        <translation>der Motor %1 hat kein Schluckvolumen: Geben Sie das Schluckvolumen des Drehwerksmotors der Maschine (m³/rad) an, um ihn zu versorgen</translation>
    </message>
    <message>
        <source>low idle %1 rpm must be below the rated speed %2 rpm</source>
        <translation>die Leerlaufdrehzahl %1 1/min muss unter der Nenndrehzahl %2 1/min liegen</translation>
    </message>
    <message>
        <source>working speed %1 rpm is above the engine&apos;s high idle %2 rpm</source>
        <translation>die Arbeitsdrehzahl %1 1/min liegt über der oberen Leerlaufdrehzahl %2 1/min des Motors</translation>
    </message>
    <message>
        <source>must be an object {…}, got %1</source>
        <translation>muss ein Objekt {…} sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be in %1, got %2</source>
        <translation>muss in %1 liegen, ist aber %2</translation>
    </message>
</context>
<context>
    <name>PowertrainChoice</name>
    <message>
        <source>Open centre</source>
        <translation>Open-Center</translation>
    </message>
    <message>
        <source>Load sensing</source>
        <translation>Load-Sensing</translation>
    </message>
    <message>
        <source>Electro-hydraulic</source>
        <translation>Elektrohydraulisch</translation>
    </message>
    <message>
        <source>Diesel engine</source>
        <translation>Dieselmotor</translation>
    </message>
    <message>
        <source>HVO engine</source>
        <translation>HVO-Motor</translation>
    </message>
    <message>
        <source>Hydrogen engine</source>
        <translation>Wasserstoffmotor</translation>
    </message>
    <message>
        <source>Diesel-electric</source>
        <translation>Dieselelektrisch</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>Grid (cable)</source>
        <translation>Netz (Kabel)</translation>
    </message>
    <message>
        <source>Fuel cell</source>
        <translation>Brennstoffzelle</translation>
    </message>
    <message>
        <source>Diesel</source>
        <translation>Diesel</translation>
    </message>
    <message>
        <source>Gas oil</source>
        <translation>Gasöl</translation>
    </message>
    <message>
        <source>HVO</source>
        <translation>HVO</translation>
    </message>
    <message>
        <source>Hydrogen</source>
        <translation>Wasserstoff</translation>
    </message>
    <message>
        <source>Constant speed</source>
        <translation>Konstante Drehzahl</translation>
    </message>
    <message>
        <source>Droop</source>
        <translation>Drehzahlabfall (P-Grad)</translation>
    </message>
    <message>
        <source>Variable speed</source>
        <translation>Variable Drehzahl</translation>
    </message>
    <message>
        <source>LFP</source>
        <translation>LFP</translation>
    </message>
    <message>
        <source>NMC</source>
        <translation>NMC</translation>
    </message>
    <message>
        <source>Lead-acid</source>
        <translation>Blei-Säure</translation>
    </message>
</context>
<context>
    <name>PowertrainParameter</name>
    <message>
        <source>Air conditioning</source>
        <translation>Klimaanlage</translation>
    </message>
    <message>
        <source>Auxiliaries</source>
        <translation>Nebenverbraucher</translation>
    </message>
    <message>
        <source>Bleed flow</source>
        <translation>Bleed-Volumenstrom</translation>
    </message>
    <message>
        <source>Buffer battery</source>
        <translation>Pufferbatterie</translation>
    </message>
    <message>
        <source>Buffer state of charge held</source>
        <translation>Gehaltener Ladezustand des Puffers</translation>
    </message>
    <message>
        <source>Bypass share</source>
        <translation>Umlaufanteil</translation>
    </message>
    <message>
        <source>Charging breaks</source>
        <translation>Ladepausen</translation>
    </message>
    <message>
        <source>Charging power in breaks</source>
        <translation>Ladeleistung in Pausen</translation>
    </message>
    <message>
        <source>Chemistry</source>
        <translation>Zellchemie</translation>
    </message>
    <message>
        <source>Cylinder efficiency</source>
        <translation>Wirkungsgrad Zylinder</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Antrieb</translation>
    </message>
    <message>
        <source>Filter time constant</source>
        <translation>Filterzeitkonstante</translation>
    </message>
    <message>
        <source>Friction at zero speed</source>
        <translation>Reibung bei Drehzahl null</translation>
    </message>
    <message>
        <source>Friction coefficient</source>
        <translation>Reibungskoeffizient</translation>
    </message>
    <message>
        <source>Friction per speed</source>
        <translation>Reibung je Drehzahl</translation>
    </message>
    <message>
        <source>Friction share at zero displacement</source>
        <translation>Reibungsanteil bei Verdrängung null</translation>
    </message>
    <message>
        <source>Fuel</source>
        <translation>Kraftstoff</translation>
    </message>
    <message>
        <source>Indicated efficiency</source>
        <translation>Indizierter Wirkungsgrad</translation>
    </message>
    <message>
        <source>Initial state of charge</source>
        <translation>Anfangsladezustand</translation>
    </message>
    <message>
        <source>Leakage coefficient</source>
        <translation>Leckagekoeffizient</translation>
    </message>
    <message>
        <source>Low idle</source>
        <translation>Leerlaufdrehzahl</translation>
    </message>
    <message>
        <source>Margin</source>
        <translation>Differenzdruck</translation>
    </message>
    <message>
        <source>Motor efficiency</source>
        <translation>Wirkungsgrad Hydromotor</translation>
    </message>
    <message>
        <source>Neutral pressure</source>
        <translation>Umlaufdruck in Neutralstellung</translation>
    </message>
    <message>
        <source>Nominal energy</source>
        <translation>Nennenergie</translation>
    </message>
    <message>
        <source>PTO efficiency</source>
        <translation>Wirkungsgrad Zapfwelle</translation>
    </message>
    <message>
        <source>Pressure above the load</source>
        <translation>Druck über der Last</translation>
    </message>
    <message>
        <source>Pump drive</source>
        <translation>Pumpenantrieb</translation>
    </message>
    <message>
        <source>Rated flow</source>
        <translation>Nennvolumenstrom</translation>
    </message>
    <message>
        <source>Rated power</source>
        <translation>Nennleistung</translation>
    </message>
    <message>
        <source>Rated pressure</source>
        <translation>Nenndruck</translation>
    </message>
    <message>
        <source>Rated speed</source>
        <translation>Nenndrehzahl</translation>
    </message>
    <message>
        <source>Shift length</source>
        <translation>Schichtdauer</translation>
    </message>
    <message>
        <source>Speed control</source>
        <translation>Drehzahlregelung</translation>
    </message>
    <message>
        <source>Standby flow share</source>
        <translation>Standby-Förderanteil</translation>
    </message>
    <message>
        <source>Standby pressure</source>
        <translation>Standby-Druck</translation>
    </message>
    <message>
        <source>State-of-charge gain</source>
        <translation>Ladezustands-Verstärkung</translation>
    </message>
    <message>
        <source>Supply</source>
        <translation>Versorgung</translation>
    </message>
    <message>
        <source>Traction motor</source>
        <translation>Fahrmotor</translation>
    </message>
    <message>
        <source>Transmission efficiency</source>
        <translation>Getriebewirkungsgrad</translation>
    </message>
    <message>
        <source>Viscous drag coefficient</source>
        <translation>Koeffizient viskose Reibung</translation>
    </message>
    <message>
        <source>Work share</source>
        <translation>Arbeitsanteil</translation>
    </message>
    <message>
        <source>Working speed</source>
        <translation>Arbeitsdrehzahl</translation>
    </message>
</context>
<context>
    <name>PowertrainParameterGroup</name>
    <message>
        <source>Battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>Consumers</source>
        <translation>Verbraucher</translation>
    </message>
    <message>
        <source>E-machine</source>
        <translation>E-Maschine</translation>
    </message>
    <message>
        <source>Engine</source>
        <translation>Motor</translation>
    </message>
    <message>
        <source>Fuel cell</source>
        <translation>Brennstoffzelle</translation>
    </message>
    <message>
        <source>Hydraulic supply</source>
        <translation>Hydraulikversorgung</translation>
    </message>
    <message>
        <source>Load sensing</source>
        <translation>Load-Sensing</translation>
    </message>
    <message>
        <source>Open centre</source>
        <translation>Open-Center</translation>
    </message>
    <message>
        <source>Prime mover</source>
        <translation>Primärantrieb</translation>
    </message>
    <message>
        <source>Pump</source>
        <translation>Pumpe</translation>
    </message>
    <message>
        <source>Shift</source>
        <translation>Schicht</translation>
    </message>
</context>
<context>
    <name>PowertrainParameterHelp</name>
    <message>
        <source>A constant load on top of the auxiliaries.</source>
        <translation>Eine konstante Last zusätzlich zu den Nebenverbrauchern.</translation>
    </message>
    <message>
        <source>A traction motor of its own; 0 = the pump&apos;s.</source>
        <translation>Ein eigener Fahrmotor; 0 = der der Pumpe.</translation>
    </message>
    <message>
        <source>Circulation pressure at full flow in neutral.</source>
        <translation>Umlaufdruck bei vollem Förderstrom in Neutralstellung.</translation>
    </message>
    <message>
        <source>Correction (SoC_ref − SoC)·P_1C added to the filtered power.</source>
        <translation>Korrektur (SoC_ref − SoC)·P_1C, zur gefilterten Leistung addiert.</translation>
    </message>
    <message>
        <source>Coulomb friction ∝ pressure.</source>
        <translation>Coulombsche Reibung ∝ Druck.</translation>
    </message>
    <message>
        <source>D_max·ω_r of the pump (or of each EH unit).</source>
        <translation>D_max·ω_r der Pumpe (oder jeder EH-Einheit).</translation>
    </message>
    <message>
        <source>Fan, alternator, controls: a constant load.</source>
        <translation>Lüfter, Lichtmaschine, Steuerung: eine konstante Last.</translation>
    </message>
    <message>
        <source>Flow through the LS bleed orifice, a share of Q_r.</source>
        <translation>Volumenstrom durch die LS-Bleed-Blende, als Anteil von Q_r.</translation>
    </message>
    <message>
        <source>Friction at x = 0 relative to full displacement.</source>
        <translation>Reibung bei x = 0 bezogen auf volle Verdrängung.</translation>
    </message>
    <message>
        <source>Friction of the hydraulic cylinders.</source>
        <translation>Reibung der Hydraulikzylinder.</translation>
    </message>
    <message>
        <source>Friction of the hydraulic motors (swing).</source>
        <translation>Reibung der Hydromotoren (Drehwerk).</translation>
    </message>
    <message>
        <source>From LPG&apos;s drive demand to the shaft or bus (0.80 for a torque converter, 1 where the drive demand already ends there).</source>
        <translation>Vom Fahrantriebsbedarf in LPG bis zur Welle oder zum Zwischenkreis (0,80 für einen Drehmomentwandler, 1, wo der Fahrantriebsbedarf bereits dort endet).</translation>
    </message>
    <message>
        <source>From the PTO shaft to the prime mover.</source>
        <translation>Von der Zapfwelle bis zum Primärantrieb.</translation>
    </message>
    <message>
        <source>Fuel of a combustion engine: density, heating value and CO₂ (diesel EN 590, gas oil, HVO, hydrogen).</source>
        <translation>Kraftstoff eines Verbrennungsmotors: Dichte, Heizwert und CO₂ (Diesel EN 590, Gasöl, HVO, Wasserstoff).</translation>
    </message>
    <message>
        <source>Hours per shift.</source>
        <translation>Stunden je Schicht.</translation>
    </message>
    <message>
        <source>Idle speed: the rest of the shift and the NRTC&apos;s 0 %.</source>
        <translation>Leerlaufdrehzahl: der Rest der Schicht und die 0 % des NRTC.</translation>
    </message>
    <message>
        <source>Laminar leakage Q_L = C_s·Q_r·p̂.</source>
        <translation>Laminare Leckage Q_L = C_s·Q_r·p̂.</translation>
    </message>
    <message>
        <source>Low-pass filter of the bus power the cell follows.</source>
        <translation>Tiefpassfilter der Zwischenkreisleistung, der die Zelle folgt.</translation>
    </message>
    <message>
        <source>NMC high-power buffer (3C charge and continuous, 5C peak).</source>
        <translation>NMC-Hochleistungspuffer (3C Laden und Dauer, 5C Spitze).</translation>
    </message>
    <message>
        <source>Negative flow control&apos;s standby flow; 1 = a fixed gear pump.</source>
        <translation>Standby-Förderstrom der Negative-Flow-Control; 1 = eine Konstant-Zahnradpumpe.</translation>
    </message>
    <message>
        <source>Net rated power; 0 = &quot;auto&quot; (1.25 × the mean bus power, rounded up to 5 kW).</source>
        <translation>Netto-Nennleistung; 0 = „auto“ (1,25 × mittlere Zwischenkreisleistung, auf 5 kW aufgerundet).</translation>
    </message>
    <message>
        <source>Opportunity charging of the battery during breaks.</source>
        <translation>Zwischenladen der Batterie in den Pausen.</translation>
    </message>
    <message>
        <source>P_0 = P_r·(a_0 + a_1·n̂): the fuel power at no load.</source>
        <translation>P_0 = P_r·(a_0 + a_1·n̂): die Kraftstoffleistung ohne Last.</translation>
    </message>
    <message>
        <source>Pack data (energy density, DoD, resistance, C-rate limits).</source>
        <translation>Pack-Daten (Energiedichte, Entladetiefe, Innenwiderstand, C-Raten-Grenzen).</translation>
    </message>
    <message>
        <source>Pack energy; 0 = &quot;auto&quot; (sized for the shift at DoD and end-of-life state of health).</source>
        <translation>Energie des Packs; 0 = „auto“ (für die Schicht ausgelegt, mit Entladetiefe und Alterungszustand am Lebensende).</translation>
    </message>
    <message>
        <source>Pressure the loss coefficients refer to.</source>
        <translation>Druck, auf den sich die Verlustkoeffizienten beziehen.</translation>
    </message>
    <message>
        <source>Pump pressure above the highest load while moving.</source>
        <translation>Pumpendruck über der höchsten Last während der Bewegung.</translation>
    </message>
    <message>
        <source>Pump pressure above the highest load.</source>
        <translation>Pumpendruck über der höchsten Last.</translation>
    </message>
    <message>
        <source>Pump pressure while no actuator moves.</source>
        <translation>Pumpendruck, solange sich kein Antrieb bewegt.</translation>
    </message>
    <message>
        <source>Rated power of the combustion engine.</source>
        <translation>Nennleistung des Verbrennungsmotors.</translation>
    </message>
    <message>
        <source>Share of the pump flow that bypasses while moving.</source>
        <translation>Anteil des Pumpenstroms, der während der Bewegung umläuft.</translation>
    </message>
    <message>
        <source>Share of the shift the cycle repeats; the rest idles.</source>
        <translation>Anteil der Schicht, in dem sich der Zyklus wiederholt; im Rest läuft die Maschine im Leerlauf.</translation>
    </message>
    <message>
        <source>Slope of the Willans line: P_f = P_0 + P_e/η_i.</source>
        <translation>Steigung der Willans-Linie: P_f = P_0 + P_e/η_i.</translation>
    </message>
    <message>
        <source>Speed at rated power.</source>
        <translation>Drehzahl bei Nennleistung.</translation>
    </message>
    <message>
        <source>Speed the engine holds with the constant-speed control.</source>
        <translation>Drehzahl, die der Motor mit der Konstantdrehzahlregelung hält.</translation>
    </message>
    <message>
        <source>Speed-proportional part of the friction power P_0.</source>
        <translation>Drehzahlproportionaler Anteil der Reibleistung P_0.</translation>
    </message>
    <message>
        <source>State of charge at the start.</source>
        <translation>Ladezustand zu Beginn.</translation>
    </message>
    <message>
        <source>State of charge the controller holds.</source>
        <translation>Ladezustand, den die Regelung hält.</translation>
    </message>
    <message>
        <source>The e-machine of the pump (diesel-electric: the generator).</source>
        <translation>Die E-Maschine der Pumpe (dieselelektrisch: der Generator).</translation>
    </message>
    <message>
        <source>The prime mover and its energy carrier: a diesel, HVO or H₂ engine on the shaft; diesel-electric, battery, cable (grid) or fuel cell on a DC bus (powertrain.md §2).</source>
        <translation>Der Primärantrieb und sein Energieträger: ein Diesel-, HVO- oder H₂-Motor an der Welle; dieselelektrisch, Batterie, Kabel (Netz) oder Brennstoffzelle an einem Gleichspannungs-Zwischenkreis (powertrain.md §2).</translation>
    </message>
    <message>
        <source>Time per shift the battery charges.</source>
        <translation>Zeit je Schicht, in der die Batterie lädt.</translation>
    </message>
    <message>
        <source>Viscous drag ∝ speed².</source>
        <translation>Viskose Reibung ∝ Drehzahl².</translation>
    </message>
    <message>
        <source>constant: the working speed; droop: n = n_hi − (n_hi − n_r)·P/P_r with n_hi = 1.07·n_r.</source>
        <translation>constant: die Arbeitsdrehzahl; droop: n = n_hi − (n_hi − n_r)·P/P_r mit n_hi = 1,07·n_r.</translation>
    </message>
    <message>
        <source>constant_speed: a variable pump at the engine&apos;s or e-motor&apos;s speed; variable_speed: an e-motor turns a fixed pump as fast as the flow needs.</source>
        <translation>constant_speed: eine Verstellpumpe mit der Drehzahl des Motors oder E-Motors; variable_speed: ein E-Motor dreht eine Konstantpumpe so schnell, wie der Volumenstrom es verlangt.</translation>
    </message>
    <message>
        <source>open_centre: one pump, open-centre valves; load_sensing: one pump, load-sensing control; electro_hydraulic: a pump and e-machine per actuator on a DC bus (powertrain.md §1.3).</source>
        <translation>open_centre: eine Pumpe, Open-Center-Ventile; load_sensing: eine Pumpe mit Load-Sensing-Regelung; electro_hydraulic: je Antrieb eine Pumpe und E-Maschine an einem Gleichspannungs-Zwischenkreis (powertrain.md §1.3).</translation>
    </message>
</context>
<context>
    <name>PowertrainVariants</name>
    <message>
        <source>A variant needs a name.</source>
        <translation>Eine Variante braucht einen Namen.</translation>
    </message>
    <message>
        <source>A variant name cannot start or end with a space.</source>
        <translation>Ein Variantenname kann nicht mit einem Leerzeichen beginnen oder enden.</translation>
    </message>
    <message>
        <source>There is already a variant named “%1”: every variant needs a name of its own.</source>
        <translation>Es gibt bereits eine Variante „%1“: Jede Variante braucht einen eigenen Namen.</translation>
    </message>
</context>
<context>
    <name>RemoveTasksCommand</name>
    <message>
        <source>Delete task %1</source>
        <translation>Aufgabe %1 löschen</translation>
    </message>
</context>
<context>
    <name>ReportExport</name>
    <message>
        <source>the computation did not finish</source>
        <translation>die Berechnung wurde nicht abgeschlossen</translation>
    </message>
    <message>
        <source>the plan has errors (see the plan check); nothing was written</source>
        <translation>der Plan enthält Fehler (siehe Planprüfung); es wurde nichts geschrieben</translation>
    </message>
    <message>
        <source>the profile is empty</source>
        <translation>das Lastprofil ist leer</translation>
    </message>
</context>
<context>
    <name>Schedule</name>
    <message>
        <source>duration extended from %1 s to %2 s: %3 %4 at %5 %6 with &quot;ramp %&quot; %7 needs it (paper Eq. 2)</source>
        <translation>duration von %1 s auf %2 s verlängert: %3 %4 bei %5 %6 mit &quot;ramp %&quot; %7 erfordern diese Dauer (Paper, Gl. 2)</translation>
    </message>
    <message>
        <source>velocity_max reduced from %1 %2 to %3 %2: at the set speed the move would end before %4 s (paper Eq. 3)</source>
        <translation>velocity_max von %1 %2 auf %3 %2 reduziert: mit der eingestellten Geschwindigkeit wäre die Bewegung vor %4 s beendet (Paper, Gl. 3)</translation>
    </message>
    <message>
        <source>%1 %2 in %3 s leaves no cruise phase: &quot;ramp %&quot; set to 0.5 (triangle) and velocity_max reduced from %4 %5 to %6 %5</source>
        <translation>%1 %2 in %3 s lassen keine Phase konstanter Geschwindigkeit zu: &quot;ramp %&quot; auf 0.5 gesetzt (Dreieck) und velocity_max von %4 %5 auf %6 %5 reduziert</translation>
    </message>
    <message>
        <source>%1 %2 at %3 %4 cannot be covered in %5 s: &quot;ramp %&quot; set to default_ramp %6 and duration extended to %7 s</source>
        <translation>%1 %2 bei %3 %4 sind in %5 s nicht zurückzulegen: &quot;ramp %&quot; auf default_ramp %6 gesetzt und duration auf %7 s verlängert</translation>
    </message>
    <message>
        <source>&quot;ramp %&quot; not given: derived %1 from duration, distance and velocity_max</source>
        <translation>&quot;ramp %&quot; nicht angegeben: %1 aus duration, Weg und velocity_max abgeleitet</translation>
    </message>
    <message>
        <source>acceleration %1 %2 exceeds a_max %3 %2: ramps lengthened to %4 s, duration %5 s → %6 s</source>
        <translation>Beschleunigung %1 %2 übersteigt a_max %3 %2: Rampen auf %4 s verlängert, duration %5 s → %6 s</translation>
    </message>
    <message>
        <source>the plan has no duration</source>
        <translation>der Plan hat keine Dauer</translation>
    </message>
    <message>
        <source>the plan expands to %1 task runs (task_repeats × cycle_repeats); at most %2 are supported</source>
        <translation>der Plan ergibt %1 Aufgabendurchläufe (task_repeats × cycle_repeats); unterstützt werden höchstens %2</translation>
    </message>
    <message>
        <source>%1 and %2 both move the %3 between %4 s and %5 s</source>
        <translation>%1 und %2 bewegen beide %3 zwischen %4 s und %5 s</translation>
    </message>
    <message>
        <source>starts the %1 at %2 %3 but it is at %4 %3; the joint jumps</source>
        <translation>startet %1 bei %2 %3, das Gelenk steht aber bei %4 %3 und springt</translation>
    </message>
    <message>
        <source> (from cycle %1 on: the cycle does not end where it starts)</source>
        <translation> (ab Zyklus %1: der Zyklus endet nicht dort, wo er beginnt)</translation>
    </message>
    <message>
        <source>the plan lasts %1 s: at Δt = %2 s that is more than %3 samples, the most LPG supports (check velocity_max and duration, or raise the sample interval)</source>
        <translation>der Plan dauert %1 s: bei Δt = %2 s sind das mehr als %3 Abtastwerte, das Maximum von LPG (velocity_max und duration prüfen oder das Abtastintervall vergrößern)</translation>
    </message>
</context>
<context>
    <name>SetSettingsCommand</name>
    <message>
        <source>Change the plan settings</source>
        <translation>Planeinstellungen ändern</translation>
    </message>
</context>
<context>
    <name>SetTaskCommand</name>
    <message>
        <source>Change the kind of task %1</source>
        <translation>Art der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the start of task %1</source>
        <translation>Start der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the duration of task %1</source>
        <translation>Dauer der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the start value of task %1</source>
        <translation>Startwert der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the end value of task %1</source>
        <translation>Endwert der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the velocity of task %1</source>
        <translation>Geschwindigkeit der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the ramp of task %1</source>
        <translation>Rampe der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the load of task %1</source>
        <translation>Last der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change the repeats of task %1</source>
        <translation>Wiederholungen der Aufgabe %1 ändern</translation>
    </message>
    <message>
        <source>Change task %1</source>
        <translation>Aufgabe %1 ändern</translation>
    </message>
</context>
<context>
    <name>Summary</name>
    <message>
        <source>duration extended (Eq. 2)</source>
        <translation>Dauer verlängert (Gl. 2)</translation>
    </message>
    <message>
        <source>velocity reduced (Eq. 3)</source>
        <translation>Geschwindigkeit reduziert (Gl. 3)</translation>
    </message>
    <message>
        <source>triangle, velocity reduced</source>
        <translation>Dreieck, Geschwindigkeit reduziert</translation>
    </message>
    <message>
        <source>unreachable: default ramp, duration extended</source>
        <translation>nicht erreichbar: Standardrampe, Dauer verlängert</translation>
    </message>
    <message>
        <source>ramp derived</source>
        <translation>Rampe abgeleitet</translation>
    </message>
    <message>
        <source>a_max: ramps lengthened</source>
        <translation>a_max: Rampen verlängert</translation>
    </message>
    <message>
        <source>cycle time %1 s × %2 cycle(s) = %3 s
</source>
        <translation>Zykluszeit %1 s × Anzahl Zyklen %2 = %3 s
</translation>
    </message>
    <message>
        <source>energy demand %1 kWh (%2 kJ per cycle), recoverable %3 kWh
</source>
        <translation>Energiebedarf %1 kWh (%2 kJ je Zyklus), rückgewinnbar %3 kWh
</translation>
    </message>
    <message>
        <source>mean power %1 kW = %2 kWh per operating hour; peak total demand %3 kW at t = %4 s
</source>
        <translation>Mittlere Leistung %1 kW = %2 kWh je Betriebsstunde; maximaler Gesamtleistungsbedarf %3 kW bei t = %4 s
</translation>
    </message>
    <message>
        <source>  %1: peak %2 kW, energy %3 kJ, recoverable %4 kJ</source>
        <translation>  %1: Spitze %2 kW, Energie %3 kJ, rückgewinnbar %4 kJ</translation>
    </message>
    <message>
        <source>, peak |F| %1 kN</source>
        <translation>, Spitze |F| %1 kN</translation>
    </message>
    <message>
        <source>, peak p %1 bar</source>
        <translation>, Spitze p %1 bar</translation>
    </message>
    <message>
        <source>, peak |M| %1 kNm</source>
        <translation>, Spitze |M| %1 kNm</translation>
    </message>
</context>
<context>
    <name>TaskClipboard</name>
    <message>
        <source>line %1: %2 columns, but a task row has at most %3 (%4)</source>
        <translation>Zeile %1: %2 Spalten, eine Aufgabenzeile hat aber höchstens %3 (%4)</translation>
    </message>
    <message>
        <source>line %1: &quot;%2&quot; is not a task of this machine</source>
        <translation>Zeile %1: „%2“ ist keine Aufgabe dieser Maschine</translation>
    </message>
    <message>
        <source>line %1, column %2 (%3): &quot;%4&quot; is not a number</source>
        <translation>Zeile %1, Spalte %2 (%3): „%4“ ist keine Zahl</translation>
    </message>
    <message>
        <source>line %1, column 2 (time_ini): &quot;%2&quot; is not a start time, &quot;append&quot; or &quot;simultan&quot;</source>
        <translation>Zeile %1, Spalte 2 (time_ini): „%2“ ist weder eine Startzeit noch „append“ oder „simultan“</translation>
    </message>
    <message>
        <source>line %1, column 9 (task_repeats): must be a whole number ≥ 1, got %2</source>
        <translation>Zeile %1, Spalte 9 (task_repeats): muss eine ganze Zahl ≥ 1 sein, erhalten: %2</translation>
    </message>
    <message>
        <source>the clipboard holds no task rows</source>
        <translation>die Zwischenablage enthält keine Aufgabenzeilen</translation>
    </message>
    <message>
        <source>expected a list of tasks [{&quot;task&quot;: …, &quot;params&quot;: {…}}, …]</source>
        <translation>erwartet wird eine Liste von Aufgaben [{&quot;task&quot;: …, &quot;params&quot;: {…}}, …]</translation>
    </message>
    <message>
        <source>the list of tasks is empty</source>
        <translation>die Liste der Aufgaben ist leer</translation>
    </message>
    <message>
        <source>the clipboard is empty</source>
        <translation>die Zwischenablage ist leer</translation>
    </message>
    <message>
        <source>the clipboard holds no text</source>
        <translation>die Zwischenablage enthält keinen Text</translation>
    </message>
</context>
<context>
    <name>TaskKind</name>
    <message>
        <source>Arm in</source>
        <translation>Stiel ein</translation>
    </message>
    <message>
        <source>Arm lift</source>
        <translation>Stiel heben</translation>
    </message>
    <message>
        <source>Arm lower</source>
        <translation>Stiel senken</translation>
    </message>
    <message>
        <source>Arm out</source>
        <translation>Stiel aus</translation>
    </message>
    <message>
        <source>Boom lift</source>
        <translation>Ausleger heben</translation>
    </message>
    <message>
        <source>Boom lower</source>
        <translation>Ausleger senken</translation>
    </message>
    <message>
        <source>Bucket curl</source>
        <translation>Ankippen</translation>
    </message>
    <message>
        <source>Bucket dump</source>
        <translation>Auskippen</translation>
    </message>
    <message>
        <source>Dig</source>
        <translation>Graben</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Fahren</translation>
    </message>
    <message>
        <source>Hitch lower</source>
        <translation>Hubwerk senken</translation>
    </message>
    <message>
        <source>Hitch raise</source>
        <translation>Hubwerk heben</translation>
    </message>
    <message>
        <source>Lift lower</source>
        <translation>Senken</translation>
    </message>
    <message>
        <source>Lift raise</source>
        <translation>Heben</translation>
    </message>
    <message>
        <source>PTO</source>
        <translation>Zapfwelle</translation>
    </message>
    <message>
        <source>Plough</source>
        <translation>Pflügen</translation>
    </message>
    <message>
        <source>Rotate</source>
        <translation>Drehen</translation>
    </message>
    <message>
        <source>Till</source>
        <translation>Bodenbearbeitung</translation>
    </message>
    <message>
        <source>Tilt back</source>
        <translation>Zurückneigen</translation>
    </message>
    <message>
        <source>Tilt forward</source>
        <translation>Vorneigen</translation>
    </message>
    <message>
        <source>Wait</source>
        <translation>Warten</translation>
    </message>
</context>
<context>
    <name>TaskKindHelp</name>
    <message>
        <source>Close the arm (θ2 decreases).</source>
        <translation>Stiel schließen (θ2 nimmt ab).</translation>
    </message>
    <message>
        <source>Curl the bucket in (θ3 decreases).</source>
        <translation>Löffel einkippen (θ3 nimmt ab).</translation>
    </message>
    <message>
        <source>Drive into the pile: penetration force K_p·b·(x − x_pile), the bucket fills to f_pen·m_max.</source>
        <translation>In das Haufwerk fahren: Eindringkraft K_p·b·(x − x_pile), die Schaufel füllt sich bis f_pen·m_max.</translation>
    </message>
    <message>
        <source>Hold every joint for the duration.</source>
        <translation>Alle Gelenke für die Dauer der Aufgabe halten.</translation>
    </message>
    <message>
        <source>Lower the boom (θ1 decreases).</source>
        <translation>Ausleger senken (θ1 nimmt ab).</translation>
    </message>
    <message>
        <source>Lower the forks (h decreases); load 0 sets the load down.</source>
        <translation>Gabel senken (h nimmt ab); load 0 setzt die Last ab.</translation>
    </message>
    <message>
        <source>Lower the lift arm (θ1 down).</source>
        <translation>Hubarm senken (θ1 abwärts).</translation>
    </message>
    <message>
        <source>Lower the three-point hitch (z decreases); load = implement mass.</source>
        <translation>Dreipunkt-Hubwerk senken (z nimmt ab); load = Masse des Anbaugeräts.</translation>
    </message>
    <message>
        <source>Open the arm (θ2 increases).</source>
        <translation>Stiel öffnen (θ2 nimmt zu).</translation>
    </message>
    <message>
        <source>Open the bucket (θ3 increases); the payload ramps to 0 with the progress.</source>
        <translation>Löffel öffnen (θ3 nimmt zu); die Nutzlast sinkt mit dem Bewegungsfortschritt auf 0.</translation>
    </message>
    <message>
        <source>Pull the arm in (θ2 decreases).</source>
        <translation>Stiel einziehen (θ2 nimmt ab).</translation>
    </message>
    <message>
        <source>Pull the arm in through the soil (cutting force k_c·b·h below the surface, payload grows); run a bucket_curl at the same time.</source>
        <translation>Stiel durch den Boden einziehen (Schnittkraft k_c·b·h unterhalb der Oberfläche, Nutzlast wächst); gleichzeitig ein bucket_curl ausführen.</translation>
    </message>
    <message>
        <source>Push the arm out (θ2 increases).</source>
        <translation>Stiel ausfahren (θ2 nimmt zu).</translation>
    </message>
    <message>
        <source>Rack the bucket back (ψ increases); in_pile: breakout.</source>
        <translation>Schaufel ankippen (ψ nimmt zu); in_pile: Losbrechen.</translation>
    </message>
    <message>
        <source>Raise the boom (θ1 increases).</source>
        <translation>Ausleger heben (θ1 nimmt zu).</translation>
    </message>
    <message>
        <source>Raise the forks (h increases); load picks a load up.</source>
        <translation>Gabel heben (h nimmt zu); mit load wird eine Last aufgenommen.</translation>
    </message>
    <message>
        <source>Raise the lift arm (θ1 up).</source>
        <translation>Hubarm heben (θ1 aufwärts).</translation>
    </message>
    <message>
        <source>Raise the three-point hitch (z increases); load = implement mass.</source>
        <translation>Dreipunkt-Hubwerk heben (z nimmt zu); load = Masse des Anbaugeräts.</translation>
    </message>
    <message>
        <source>Run the PTO from value_ini to value_fin [rpm] with an implement; it stays coupled after the task.</source>
        <translation>Zapfwelle mit einem Anbaugerät von value_ini bis value_fin [rpm] betreiben; das Anbaugerät bleibt nach der Aufgabe angekuppelt.</translation>
    </message>
    <message>
        <source>Slew the upper carriage (ψ).</source>
        <translation>Oberwagen schwenken (ψ).</translation>
    </message>
    <message>
        <source>Slew the upper structure (ψ).</source>
        <translation>Oberwagen schwenken (ψ).</translation>
    </message>
    <message>
        <source>Tilt the mast back (β increases).</source>
        <translation>Hubmast zurückneigen (β nimmt zu).</translation>
    </message>
    <message>
        <source>Tilt the mast forward (β decreases).</source>
        <translation>Hubmast vorneigen (β nimmt ab).</translation>
    </message>
    <message>
        <source>Tip the bucket (ψ decreases); the payload ramps to 0 with the progress.</source>
        <translation>Schaufel auskippen (ψ nimmt ab); die Nutzlast sinkt mit dem Bewegungsfortschritt auf 0.</translation>
    </message>
    <message>
        <source>Travel along x; value_ini/value_fin may be omitted (distance v·D·(1 − r)).</source>
        <translation>Fahren entlang x; value_ini/value_fin können entfallen (Weg v·D·(1 − r)).</translation>
    </message>
    <message>
        <source>Travel with a tillage, seeding or planting implement&apos;s D497 draft.</source>
        <translation>Fahren mit dem Zugkraftbedarf eines Bodenbearbeitungs-, Sä- oder Pflanzgeräts nach D497.</translation>
    </message>
    <message>
        <source>Travel with the implement&apos;s D497 draft through the soil.</source>
        <translation>Fahren mit dem Zugkraftbedarf des Anbaugeräts nach D497 durch den Boden.</translation>
    </message>
    <message>
        <source>Travel without implement draft (road or headland).</source>
        <translation>Fahren ohne Zugkraftbedarf eines Anbaugeräts (Straße oder Vorgewende).</translation>
    </message>
</context>
<context>
    <name>TaskParamHelp</name>
    <message>
        <source>Breakout chip thickness (default: the machine&apos;s).</source>
        <translation>Spandicke beim Losbrechen (Standard: die der Maschine).</translation>
    </message>
    <message>
        <source>Breakout cutting resistance (default: the machine&apos;s).</source>
        <translation>Schneidwiderstand beim Losbrechen (Standard: der der Maschine).</translation>
    </message>
    <message>
        <source>Chip thickness h (default 0.17 m).</source>
        <translation>Spandicke h (Standard 0,17 m).</translation>
    </message>
    <message>
        <source>Crop throughput Q (balers).</source>
        <translation>Gutdurchsatz Q (Pressen).</translation>
    </message>
    <message>
        <source>Curl in the pile: breakout force and the bucket fills to m_max with the progress.</source>
        <translation>Ankippen im Haufwerk: Losbrechkraft, und die Schaufel füllt sich mit dem Fortschritt bis m_max.</translation>
    </message>
    <message>
        <source>Driveline inertia at the PTO shaft (default: the tractor&apos;s pto.J).</source>
        <translation>Trägheitsmoment des Antriebsstrangs an der Zapfwelle (Standard: pto.J des Traktors).</translation>
    </message>
    <message>
        <source>Fill fraction after penetrating s_p (default: the machine&apos;s).</source>
        <translation>Füllgrad nach dem Eindringen um s_p (Standard: der der Maschine).</translation>
    </message>
    <message>
        <source>Ground; sets the rolling resistance (asphalt 0.015, gravel 0.04, soil 0.08, forest 0.15, sand 0.15).</source>
        <translation>Untergrund; bestimmt den Rollwiderstand (asphalt 0,015, gravel 0,04, soil 0,08, forest 0,15, sand 0,15).</translation>
    </message>
    <message>
        <source>Height of the soil surface relative to the boom foot pin A (default: the ground, −pin_A_height).</source>
        <translation>Höhe der Bodenoberfläche über dem Auslegerfußbolzen A (Standard: der Boden, −pin_A_height).</translation>
    </message>
    <message>
        <source>Number of rows (drill, planter).</source>
        <translation>Anzahl der Reihen (Drillmaschine, Einzelkornsägerät).</translation>
    </message>
    <message>
        <source>Number of tools (subsoiler, cultivator).</source>
        <translation>Anzahl der Werkzeuge (Tieflockerer, Grubber).</translation>
    </message>
    <message>
        <source>Overrides the tractor&apos;s drive type.</source>
        <translation>Ersetzt die Antriebsart des Traktors.</translation>
    </message>
    <message>
        <source>PTO implement (P_ss = a + b·w + c·Q).</source>
        <translation>Zapfwellengerät (P_ss = a + b·w + c·Q).</translation>
    </message>
    <message>
        <source>Penetration depth: the pile face is at value_fin − s_p.</source>
        <translation>Eindringtiefe: die Haufwerksfront liegt bei value_fin − s_p.</translation>
    </message>
    <message>
        <source>Penetration resistance; overrides material.</source>
        <translation>Eindringwiderstand; ersetzt material.</translation>
    </message>
    <message>
        <source>Rolling-resistance coefficient f; overrides surface.</source>
        <translation>Rollwiderstandsbeiwert f; ersetzt surface.</translation>
    </message>
    <message>
        <source>Rolling-resistance coefficient f; overrides the truck&apos;s.</source>
        <translation>Rollwiderstandsbeiwert f; ersetzt den des Staplers.</translation>
    </message>
    <message>
        <source>Rolling-resistance coefficient f; overrides undercarriage.</source>
        <translation>Rollwiderstandsbeiwert f; ersetzt undercarriage.</translation>
    </message>
    <message>
        <source>Sets K_p from the machine (default gravel).</source>
        <translation>Bestimmt K_p aus den Daten der Maschine (Standard gravel).</translation>
    </message>
    <message>
        <source>Sets the rolling resistance (crawler f_crawler, wheeled f_wheeled); default: the machine&apos;s undercarriage.</source>
        <translation>Bestimmt den Rollwiderstand (crawler f_crawler, wheeled f_wheeled); Standard: das Fahrwerk der Maschine.</translation>
    </message>
    <message>
        <source>Slope along +x in percent (default 0).</source>
        <translation>Steigung in +x-Richtung in Prozent (Standard 0).</translation>
    </message>
    <message>
        <source>Soil class 3, 4 or 5; sets k_c from the machine&apos;s table.</source>
        <translation>Bodenklasse 3, 4 oder 5; bestimmt k_c aus der Tabelle der Maschine.</translation>
    </message>
    <message>
        <source>Soil texture; sets F_i.</source>
        <translation>Bodenart; bestimmt F_i.</translation>
    </message>
    <message>
        <source>Specific cutting resistance; overrides soil_class.</source>
        <translation>Spezifischer Schneidwiderstand; ersetzt soil_class.</translation>
    </message>
    <message>
        <source>Steady-state PTO power at the rated speed; replaces the implement&apos;s.</source>
        <translation>Stationäre Zapfwellenleistung bei Nenndrehzahl; ersetzt die des Geräts.</translation>
    </message>
    <message>
        <source>Table 3.1 implement (default: the tractor&apos;s mounted implement).</source>
        <translation>Gerät nach Tabelle 3.1 (Standard: das angebaute Gerät des Traktors).</translation>
    </message>
    <message>
        <source>Traction surface; with the drive type it sets the tractive efficiency TE.</source>
        <translation>Fahrbahn; bestimmt mit der Antriebsart den Zugwirkungsgrad TE.</translation>
    </message>
    <message>
        <source>Working depth T.</source>
        <translation>Arbeitstiefe T.</translation>
    </message>
    <message>
        <source>Working width W.</source>
        <translation>Arbeitsbreite W.</translation>
    </message>
    <message>
        <source>Working width w (mower).</source>
        <translation>Arbeitsbreite w (Mähwerk).</translation>
    </message>
    <message>
        <source>road (f_road, default) or field (f_field): road and headland travel (S5).</source>
        <translation>road (f_road, Standard) oder field (f_field): Straßen- und Vorgewendefahrt (S5).</translation>
    </message>
</context>
<context>
    <name>Variability</name>
    <message>
        <source>%1 must be a number, got %2</source>
        <translation>%1 muss eine Zahl sein, ist aber %2</translation>
    </message>
    <message>
        <source>%1 must be in %2%3, %4], got %5</source>
        <translation>%1 muss in %2%3, %4] liegen, ist aber %5</translation>
    </message>
    <message>
        <source>&quot;variability&quot; must be an object {&quot;operator&quot;: &quot;average&quot;, …}, got %1</source>
        <translation>&quot;variability&quot; muss ein Objekt {&quot;operator&quot;: &quot;average&quot;, …} sein, ist aber %1</translation>
    </message>
    <message>
        <source>variability.operator must be &quot;novice&quot;, &quot;average&quot; or &quot;expert&quot;, got %1</source>
        <translation>variability.operator muss &quot;novice&quot;, &quot;average&quot; oder &quot;expert&quot; sein, ist aber %1</translation>
    </message>
    <message>
        <source>variability.seed must be a whole number in [0, 2^53], got %1</source>
        <translation>variability.seed muss eine ganze Zahl in [0, 2^53] sein, ist aber %1</translation>
    </message>
    <message>
        <source>unknown key %1%2</source>
        <translation>unbekannter Schlüssel %1%2</translation>
    </message>
    <message>
        <source>variability.%1 must be an object, got %2</source>
        <translation>variability.%1 muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>unknown operator preset &quot;%1&quot;; available: novice, average, expert</source>
        <translation>unbekannte Bedienervorgabe &quot;%1&quot;; verfügbar: novice, average, expert</translation>
    </message>
    <message>
        <source>variability.variants must be a whole number in [1, %1], got %2</source>
        <translation>variability.variants muss eine ganze Zahl in [1, %1] sein, ist aber %2</translation>
    </message>
</context>
<context>
    <name>lpg::ui::ActuatorSummaryModel</name>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>at t = %1</source>
        <translation>bei t = %1</translation>
    </message>
    <message>
        <source>Actuator</source>
        <translation>Aktor</translation>
    </message>
    <message>
        <source>Peak demand
[kW]</source>
        <translation>Spitzenbedarf
[kW]</translation>
    </message>
    <message>
        <source>at
[s]</source>
        <translation>bei
[s]</translation>
    </message>
    <message>
        <source>Mean demand
[kW]</source>
        <translation>Mittl. Bedarf
[kW]</translation>
    </message>
    <message>
        <source>Energy demand
[kJ]</source>
        <translation>Energiebedarf
[kJ]</translation>
    </message>
    <message>
        <source>Recoverable
[kJ]</source>
        <translation>Rückgewinnbar
[kJ]</translation>
    </message>
    <message>
        <source>Peak force
[kN]</source>
        <translation>Spitzenkraft
[kN]</translation>
    </message>
    <message>
        <source>Peak pressure
[bar]</source>
        <translation>Spitzendruck
[bar]</translation>
    </message>
</context>
<context>
    <name>lpg::ui::BoxTableModel</name>
    <message>
        <source>Block</source>
        <translation>Block</translation>
    </message>
    <message>
        <source>Mass
[kg]</source>
        <translation>Masse
[kg]</translation>
    </message>
    <message>
        <source>Length
[m]</source>
        <translation>Länge
[m]</translation>
    </message>
    <message>
        <source>Width
[m]</source>
        <translation>Breite
[m]</translation>
    </message>
    <message>
        <source>d
[m]</source>
        <translation>d
[m]</translation>
    </message>
    <message>
        <source>Name of the block (upper frame, counterweight …)</source>
        <translation>Name des Blocks (Oberwagenrahmen, Gegengewicht …)</translation>
    </message>
    <message>
        <source>Mass of the block [kg], ≥ 0</source>
        <translation>Masse des Blocks [kg], ≥ 0</translation>
    </message>
    <message>
        <source>Extent along the boom direction [m], ≥ 0</source>
        <translation>Ausdehnung in Auslegerrichtung [m], ≥ 0</translation>
    </message>
    <message>
        <source>Extent across [m], ≥ 0</source>
        <translation>Ausdehnung quer dazu [m], ≥ 0</translation>
    </message>
    <message>
        <source>Signed distance of the block&apos;s centre from the slew axis [m]; negative = behind the axis</source>
        <translation>Vorzeichenbehafteter Abstand des Blockmittelpunkts von der Drehachse [m]; negativ = hinter der Achse</translation>
    </message>
    <message>
        <source>Change block %1</source>
        <translation>Block %1 ändern</translation>
    </message>
    <message>
        <source>block %1</source>
        <translation>Block %1</translation>
    </message>
    <message>
        <source>Add upper-carriage block</source>
        <translation>Oberwagenblock hinzufügen</translation>
    </message>
    <message>
        <source>Remove upper-carriage block %1</source>
        <translation>Oberwagenblock %1 entfernen</translation>
    </message>
</context>
<context>
    <name>lpg::ui::ChartPanel</name>
    <message>
        <source>Joint angle</source>
        <translation>Gelenkwinkel</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Drehzahl</translation>
    </message>
    <message>
        <source>Joint velocity</source>
        <translation>Gelenkgeschwindigkeit</translation>
    </message>
    <message>
        <source>Velocity</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Drehzahländerung</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Beschleunigung</translation>
    </message>
    <message>
        <source>Force</source>
        <translation>Kraft</translation>
    </message>
    <message>
        <source>Pressure</source>
        <translation>Druck</translation>
    </message>
    <message>
        <source>Torque</source>
        <translation>Drehmoment</translation>
    </message>
    <message>
        <source>Power</source>
        <translation>Leistung</translation>
    </message>
    <message>
        <source>Reset &amp;Zoom</source>
        <translation>&amp;Zoom zurücksetzen</translation>
    </message>
    <message>
        <source>Show the whole plan in every chart (Ctrl+0, or double-click)</source>
        <translation>Den ganzen Plan in jedem Diagramm zeigen (Strg+0 oder Doppelklick)</translation>
    </message>
    <message>
        <source>&amp;Horizontal Zoom Only</source>
        <translation>Nur &amp;horizontal zoomen</translation>
    </message>
    <message>
        <source>Rubber band zooms only the time axis; the value axes keep fitting the data</source>
        <translation>Das Auswahlrechteck zoomt nur die Zeitachse; die Werteachsen passen sich weiter an die Daten an</translation>
    </message>
    <message>
        <source>Show &amp;Accelerations</source>
        <translation>&amp;Beschleunigungen anzeigen</translation>
    </message>
    <message>
        <source>A chart of the joint accelerations</source>
        <translation>Ein Diagramm der Gelenkbeschleunigungen</translation>
    </message>
    <message>
        <source>Export &amp;Charts…</source>
        <translation>&amp;Diagramme exportieren…</translation>
    </message>
    <message>
        <source>Save the stacked charts as a PNG or SVG image</source>
        <translation>Die gestapelten Diagramme als PNG- oder SVG-Bild speichern</translation>
    </message>
    <message>
        <source>&amp;Copy Visible Range as CSV</source>
        <translation>Sichtbaren Bereich als &amp;CSV kopieren</translation>
    </message>
    <message>
        <source>Copy every visible series in the zoomed time window, at full resolution, as CSV</source>
        <translation>Alle sichtbaren Datenreihen im gezoomten Zeitfenster in voller Auflösung als CSV kopieren</translation>
    </message>
    <message>
        <source>Clear Second Cursor</source>
        <translation>Zweiten Cursor entfernen</translation>
    </message>
    <message>
        <source>What the load chart shows: cylinder and traction forces [kN], cylinder pressures [bar] or joint torques [kNm]</source>
        <translation>Was das Lastdiagramm zeigt: Zylinder- und Zugkräfte [kN], Zylinderdrücke [bar] oder Gelenkmomente [kNm]</translation>
    </message>
    <message>
        <source>Load:</source>
        <translation>Last:</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>No charts: the plan has errors (see the plan check).</source>
        <translation>Keine Diagramme: Der Plan enthält Fehler (siehe Planprüfung).</translation>
    </message>
    <message>
        <source>%1 (right axis, %2)</source>
        <translation>%1 (rechte Achse, %2)</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Gesamt</translation>
    </message>
    <message>
        <source>Recoverable</source>
        <translation>Rückgewinnbar</translation>
    </message>
    <message>
        <source>%1 recoverable</source>
        <translation>%1 rückgewinnbar</translation>
    </message>
    <message>
        <source>Total recoverable</source>
        <translation>Gesamt rückgewinnbar</translation>
    </message>
    <message>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>No profile: the plan has errors or is still being computed.</source>
        <translation>Kein Profil: Der Plan enthält Fehler oder wird noch berechnet.</translation>
    </message>
    <message>
        <source>Cursor %1 — click a chart to move it, Shift+click for a second cursor (Δt and energies)</source>
        <translation>Cursor %1 — Klick in ein Diagramm verschiebt ihn, Umschalt+Klick setzt einen zweiten Cursor (Δt und Energien)</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Cursor %1 · second cursor %2 · Δt %3 · energy demand: %4</source>
        <translation>Cursor %1 · zweiter Cursor %2 · Δt %3 · Energiebedarf: %4</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>No profile: the plan has errors (see the plan check).</source>
        <translation>Kein Profil: Der Plan enthält Fehler (siehe Planprüfung).</translation>
    </message>
    <message>
        <source>t = %1</source>
        <translation>t = %1</translation>
    </message>
    <message>
        <source>Move Cursor Here</source>
        <translation>Cursor hierher verschieben</translation>
    </message>
    <message>
        <source>Set Second Cursor Here</source>
        <translation>Zweiten Cursor hierher setzen</translation>
    </message>
    <message>
        <source>There are no charts to export: the plan has no computed profile.</source>
        <translation>Es gibt keine Diagramme zum Exportieren: Für den Plan ist kein Profil berechnet.</translation>
    </message>
    <message>
        <source>LPG charts — %1</source>
        <translation>LPG-Diagramme — %1</translation>
    </message>
    <message>
        <source>Load profile of %1, %2 to %3</source>
        <translation>Lastprofil von %1, %2 bis %3</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>There are no charts to export.</source>
        <translation>Es gibt keine Diagramme zum Exportieren.</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>Export Charts</source>
        <translation>Diagramme exportieren</translation>
    </message>
    <message>
        <source>Image Size</source>
        <translation>Bildgröße</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>&amp;Width:</source>
        <translation>&amp;Breite:</translation>
    </message>
    <message>
        <source>&amp;Height:</source>
        <translation>&amp;Höhe:</translation>
    </message>
    <message>
        <source>Exported the charts to %1</source>
        <translation>Diagramme nach %1 exportiert</translation>
    </message>
    <message>
        <source>Nothing to copy: the plan has no computed profile.</source>
        <translation>Nichts zu kopieren: Für den Plan ist kein Profil berechnet.</translation>
    </message>
    <message>
        <source>Copied %1 to %2 (%3 rows) as CSV</source>
        <translation>%1 bis %2 (%3 Zeilen) als CSV kopiert</translation>
    </message>
    <message>
        <source>Reset Zoom</source>
        <comment>chart toolbar button; short</comment>
        <translation>Gesamtansicht</translation>
    </message>
    <message>
        <source>Horizontal Zoom Only</source>
        <comment>chart toolbar button; short</comment>
        <translation>Nur Zeitachse</translation>
    </message>
    <message>
        <source>Export Charts…</source>
        <comment>chart toolbar button; short</comment>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>Accelerations</source>
        <comment>chart toolbar button; short</comment>
        <translation>Beschleunigungen</translation>
    </message>
    <message>
        <source>Copy Range as CSV</source>
        <comment>chart toolbar button; short</comment>
        <translation>Bereich als CSV</translation>
    </message>
    <message>
        <source>Pump pressure</source>
        <translation>Pumpendruck</translation>
    </message>
    <message>
        <source>Pump flow</source>
        <translation>Pumpenförderstrom</translation>
    </message>
    <message>
        <source>Fuel</source>
        <translation>Kraftstoff</translation>
    </message>
    <message>
        <source>Hydrogen</source>
        <translation>Wasserstoff</translation>
    </message>
    <message>
        <source>State of charge</source>
        <translation>Ladezustand</translation>
    </message>
    <message>
        <source>Powertrain</source>
        <translation>Antriebsstrang</translation>
    </message>
    <message>
        <source>Prime mover</source>
        <translation>Antriebsmaschine</translation>
    </message>
    <message>
        <source>Fuel cell</source>
        <translation>Brennstoffzelle</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>Fuel rate</source>
        <translation>Kraftstoffverbrauch</translation>
    </message>
    <message>
        <source> · variant %1</source>
        <translation> · Variante %1</translation>
    </message>
</context>
<context>
    <name>lpg::ui::CheckMessageModel</name>
    <message>
        <source>plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>%1 adjusted, %2 warning(s), %3 error(s)</source>
        <translation>%1 angepasst, %2 Warnung(en), %3 Fehler</translation>
    </message>
</context>
<context>
    <name>lpg::ui::CheckPanel</name>
    <message>
        <source>Show information messages</source>
        <translation>Infomeldungen anzeigen</translation>
    </message>
    <message>
        <source>Also list facts such as derived ramps</source>
        <translation>Auch Hinweise wie abgeleitete Rampen auflisten</translation>
    </message>
</context>
<context>
    <name>lpg::ui::DocumentFiles</name>
    <message>
        <source>LPG plans (*.lpg.json);;JSON files (*.json);;All files (*)</source>
        <translation>LPG-Pläne (*.lpg.json);;JSON-Dateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source> (example)</source>
        <translation> (Beispiel)</translation>
    </message>
    <message>
        <source>… and more</source>
        <translation>… und weitere</translation>
    </message>
    <message>
        <source>Could not open %1:

%2</source>
        <translation>%1 konnte nicht geöffnet werden:

%2</translation>
    </message>
    <message>
        <source>%1 (example)</source>
        <translation>%1 (Beispiel)</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>The example plan %1 was not found: LPG&apos;s data directory (share/lpg) is missing; set LPG_DATA_DIR.</source>
        <translation>Der Beispielplan %1 wurde nicht gefunden: Das Datenverzeichnis von LPG (share/lpg) fehlt; setzen Sie LPG_DATA_DIR.</translation>
    </message>
    <message>
        <source>Could not save %1:

%2</source>
        <translation>%1 konnte nicht gespeichert werden:

%2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Could not import %1:

%2</source>
        <translation>%1 konnte nicht importiert werden:

%2</translation>
    </message>
    <message>
        <source>Unsaved Changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The plan %1 has unsaved changes. Save them?</source>
        <translation>Der Plan %1 hat ungespeicherte Änderungen. Möchten Sie sie speichern?</translation>
    </message>
    <message>
        <source>New plan</source>
        <translation>Neuer Plan</translation>
    </message>
    <message>
        <source>Open Plan</source>
        <translation>Plan öffnen</translation>
    </message>
    <message>
        <source>Save Plan</source>
        <translation>Plan speichern</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>Save Plan As</source>
        <translation>Plan speichern unter</translation>
    </message>
    <message>
        <source>Import Paper Listing</source>
        <translation>Listing aus dem Paper importieren</translation>
    </message>
    <message>
        <source>Paper listings (task_list = [...]) (*.txt *.py);;All files (*)</source>
        <translation>Listings aus dem Paper (task_list = [...]) (*.txt *.py);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>No machine presets were found.</source>
        <translation>Es wurden keine Maschinenvorlagen gefunden.</translation>
    </message>
    <message>
        <source>The listing gives only the tasks. Machine to run them on:</source>
        <translation>Das Listing enthält nur die Aufgaben. Maschine, die sie ausführen soll:</translation>
    </message>
    <message>
        <source>(no recent plans)</source>
        <translation>(keine zuletzt geöffneten Pläne)</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>Liste leeren</translation>
    </message>
    <message>
        <source>(no examples found)</source>
        <translation>(keine Beispiele gefunden)</translation>
    </message>
    <message>
        <source>Restore Unsaved Plan</source>
        <translation>Ungespeicherten Plan wiederherstellen</translation>
    </message>
    <message>
        <source>LPG did not exit cleanly last time. The plan %1 had unsaved changes; they were autosaved at %2.

Restore them?</source>
        <translation>LPG wurde beim letzten Mal nicht ordnungsgemäß beendet. Der Plan %1 hatte ungespeicherte Änderungen; sie wurden am %2 automatisch gesichert.

Möchten Sie sie wiederherstellen?</translation>
    </message>
    <message>
        <source>(untitled)</source>
        <translation>(unbenannt)</translation>
    </message>
    <message>
        <source>Restored the autosaved plan %1</source>
        <translation>Automatisch gesicherten Plan %1 wiederhergestellt</translation>
    </message>
    <message>
        <source>The autosave could not be read:

%1</source>
        <translation>Die automatische Sicherung konnte nicht gelesen werden:

%1</translation>
    </message>
</context>
<context>
    <name>lpg::ui::DocumentationWindow</name>
    <message>
        <source>&lt;h3&gt;LPG %1&lt;/h3&gt;&lt;p&gt;Load Profile Generator for non-road mobile machinery: from a plan of working tasks to the joint motions and the force, pressure and power at every actuator over time.&lt;/p&gt;&lt;p&gt;The method follows:&lt;br&gt;S. Kapustyan, P. Tetey, T. Grube, J. Linssen: &lt;i&gt;Development of a Load Profile Generator for Non-road Mobile Machinery&lt;/i&gt;. Forschungszentrum Jülich GmbH, Institute of Climate and Energy Systems (ICE-2), and Technische Hochschule Mittelhessen, CCCE.&lt;/p&gt;&lt;p&gt;Every equation as implemented, with the paper&apos;s equation numbers and the corrections of the paper: Help → Model Documentation.&lt;/p&gt;&lt;p&gt;Licence: MIT. Built with Qt %2 and Eigen.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;LPG %1&lt;/h3&gt;&lt;p&gt;Lastprofil-Generator für mobile Arbeitsmaschinen: vom Plan der Arbeitsaufgaben zu den Gelenkbewegungen und zu Kraft, Druck und Leistung an jedem Aktor über der Zeit.&lt;/p&gt;&lt;p&gt;Die Methode folgt:&lt;br&gt;S. Kapustyan, P. Tetey, T. Grube, J. Linssen: &lt;i&gt;Development of a Load Profile Generator for Non-road Mobile Machinery&lt;/i&gt;. Forschungszentrum Jülich GmbH, Institute of Climate and Energy Systems (ICE-2), und Technische Hochschule Mittelhessen, CCCE.&lt;/p&gt;&lt;p&gt;Alle Gleichungen wie implementiert, mit den Gleichungsnummern der Veröffentlichung und ihren Korrekturen: Hilfe → Modelldokumentation.&lt;/p&gt;&lt;p&gt;Lizenz: MIT. Erstellt mit Qt %2 und Eigen.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>LPG Model Documentation</source>
        <translation>LPG-Modelldokumentation</translation>
    </message>
    <message>
        <source>The model documentation %1 could not be read: %2</source>
        <translation>Die Modelldokumentation %1 konnte nicht gelesen werden: %2</translation>
    </message>
</context>
<context>
    <name>lpg::ui::EnsemblePanel</name>
    <message>
        <source>Novice</source>
        <translation>Anfänger</translation>
    </message>
    <message>
        <source>Average</source>
        <translation>Durchschnitt</translation>
    </message>
    <message>
        <source>Expert</source>
        <translation>Experte</translation>
    </message>
    <message>
        <source>The operator preset the settings start from (variability.md §1)</source>
        <translation>Die Bedienervorgabe, von der die Einstellungen ausgehen (variability.md §1)</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>Bediener:</translation>
    </message>
    <message>
        <source>Speed, median:</source>
        <translation>Geschwindigkeit, Median:</translation>
    </message>
    <message>
        <source>Median speed factor of a task: velocity × f, duration ÷ f; (0, 3]</source>
        <translation>Median des Geschwindigkeitsfaktors einer Aufgabe: Geschwindigkeit × f, Dauer ÷ f; (0, 3]</translation>
    </message>
    <message>
        <source>Speed, sigma:</source>
        <translation>Geschwindigkeit, Sigma:</translation>
    </message>
    <message>
        <source>Log-normal spread of the speed factor from task to task; [0, 1]</source>
        <translation>Log-normale Streuung des Geschwindigkeitsfaktors von Aufgabe zu Aufgabe; [0, 1]</translation>
    </message>
    <message>
        <source>Between operators, sigma:</source>
        <translation>Zwischen Bedienern, Sigma:</translation>
    </message>
    <message>
        <source>One speed factor per variant (an operator); [0, 1]</source>
        <translation>Ein Geschwindigkeitsfaktor je Variante (ein Bediener); [0, 1]</translation>
    </message>
    <message>
        <source>Pause, mean:</source>
        <translation>Pause, Mittel:</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Mean of the exponential pause before every appended task; [0, 60] s</source>
        <translation>Mittelwert der exponentiellen Pause vor jeder angehängten Aufgabe; [0, 60] s</translation>
    </message>
    <message>
        <source>Payload, CV:</source>
        <translation>Nutzlast, VK:</translation>
    </message>
    <message>
        <source>Coefficient of variation of the payload (clamped to 0.5 … 1.5 × load); [0, 1]</source>
        <translation>Variationskoeffizient der Nutzlast (begrenzt auf 0,5 … 1,5 × Last); [0, 1]</translation>
    </message>
    <message>
        <source>Position, sigma (angles):</source>
        <translation>Position, Sigma (Winkel):</translation>
    </message>
    <message>
        <source>Scatter of the end angle of a joint motion; [0, 10]°</source>
        <translation>Streuung des Endwinkels einer Gelenkbewegung; [0, 10]°</translation>
    </message>
    <message>
        <source>Position, sigma (lengths):</source>
        <translation>Position, Sigma (Längen):</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>Scatter of the end position of a travel or stroke; [0, 1] m</source>
        <translation>Streuung der Endposition einer Fahrt oder eines Hubs; [0, 1] m</translation>
    </message>
    <message>
        <source>Variants N, the nominal plan (variant 0) included</source>
        <translation>Varianten N, einschließlich des Nominalplans (Variante 0)</translation>
    </message>
    <message>
        <source>Variants N:</source>
        <translation>Varianten N:</translation>
    </message>
    <message>
        <source>The generator&apos;s seed: the same seed gives the same variants anywhere</source>
        <translation>Startwert des Generators: derselbe Startwert ergibt überall dieselben Varianten</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source>&amp;Run Ensemble</source>
        <translation>Ensemble &amp;berechnen</translation>
    </message>
    <message>
        <source>Compute N variants of the plan on every core (Ctrl+Shift+E)</source>
        <translation>N Varianten des Plans auf allen Kernen berechnen (Strg+Umschalt+E)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>%v of %m variants</source>
        <translation>%v von %m Varianten</translation>
    </message>
    <message>
        <source>Double-click a variant to open it as a plan of its own</source>
        <translation>Doppelklick auf eine Variante öffnet sie als eigenen Plan</translation>
    </message>
    <message>
        <source>Variants</source>
        <translation>Varianten</translation>
    </message>
    <message>
        <source>Share of the time [%]</source>
        <translation>Zeitanteil [%]</translation>
    </message>
    <message>
        <source>Total demand [kW]</source>
        <translation>Gesamtbedarf [kW]</translation>
    </message>
    <message>
        <source>The load-duration curve appears when the plan has been computed.</source>
        <translation>Die Dauerlinie erscheint, sobald der Plan berechnet ist.</translation>
    </message>
    <message>
        <source>Load Duration</source>
        <translation>Dauerlinie</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Zeit [s]</translation>
    </message>
    <message>
        <source>Total demand, window mean [kW]</source>
        <translation>Gesamtbedarf, Fenstermittel [kW]</translation>
    </message>
    <message>
        <source>Run an ensemble to see the P5–P95 band of the total demand over time.</source>
        <translation>Berechnen Sie ein Ensemble, um das P5–P95-Band des Gesamtbedarfs über der Zeit zu sehen.</translation>
    </message>
    <message>
        <source>Time Bands</source>
        <translation>Zeitbänder</translation>
    </message>
    <message>
        <source>Energy per hour [kWh/h]</source>
        <translation>Energie je Stunde [kWh/h]</translation>
    </message>
    <message>
        <source>Run an ensemble to see the spread of the energy per hour.</source>
        <translation>Berechnen Sie ein Ensemble, um die Streuung der Energie je Stunde zu sehen.</translation>
    </message>
    <message>
        <source>Peak demand [kW]</source>
        <translation>Spitzenbedarf [kW]</translation>
    </message>
    <message>
        <source>Run an ensemble to see the spread of the peak power.</source>
        <translation>Berechnen Sie ein Ensemble, um die Streuung der Spitzenleistung zu sehen.</translation>
    </message>
    <message>
        <source>Histograms</source>
        <translation>Histogramme</translation>
    </message>
    <message>
        <source>Operator preset %1</source>
        <translation>Bedienervorgabe %1</translation>
    </message>
    <message>
        <source>Speed median</source>
        <translation>Geschwindigkeitsmedian</translation>
    </message>
    <message>
        <source>Speed sigma</source>
        <translation>Geschwindigkeits-Sigma</translation>
    </message>
    <message>
        <source>Operator sigma</source>
        <translation>Bediener-Sigma</translation>
    </message>
    <message>
        <source>Mean pause</source>
        <translation>Mittlere Pause</translation>
    </message>
    <message>
        <source>Payload CV</source>
        <translation>Nutzlast-VK</translation>
    </message>
    <message>
        <source>Position sigma (angles)</source>
        <translation>Positions-Sigma (Winkel)</translation>
    </message>
    <message>
        <source>Position sigma (lengths)</source>
        <translation>Positions-Sigma (Längen)</translation>
    </message>
    <message>
        <source>Variants N</source>
        <translation>Varianten N</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Ensemble: %1</source>
        <translation>Ensemble: %1</translation>
    </message>
    <message numerus="yes">
        <source>Computing %n variant(s)…</source>
        <translation>
            <numerusform>Berechne %n Variante …</numerusform>
            <numerusform>Berechne %n Varianten …</numerusform>
        </translation>
    </message>
    <message>
        <source>The plan has errors; no ensemble was computed: %1</source>
        <translation>Der Plan hat Fehler; es wurde kein Ensemble berechnet: %1</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 variants; the results shown are the previous ones.</source>
        <translation>Nach %1 von %2 Varianten abgebrochen; angezeigt werden die vorigen Ergebnisse.</translation>
    </message>
    <message numerus="yes">
        <source>Ensemble of %n variant(s) computed in %1 s</source>
        <translation>
            <numerusform>Ensemble aus %n Variante in %1 s berechnet</numerusform>
            <numerusform>Ensemble aus %n Varianten in %1 s berechnet</numerusform>
        </translation>
    </message>
    <message>
        <source>Set the operator&apos;s variability and press Run: variant 0 is the nominal plan, every other variant a seeded variation of it.</source>
        <translation>Stellen Sie die Variabilität des Bedieners ein und drücken Sie Berechnen: Variante 0 ist der Nominalplan, jede andere Variante eine reproduzierbare Abwandlung davon.</translation>
    </message>
    <message>
        <source>%1 variants, %2 failed, seed %3, operator %4.</source>
        <translation>%1 Varianten, %2 fehlgeschlagen, Startwert %3, Bediener %4.</translation>
    </message>
    <message>
        <source>The plan has changed since: run again to update.</source>
        <translation>Der Plan wurde seitdem geändert: zum Aktualisieren erneut berechnen.</translation>
    </message>
    <message>
        <source>P5–P95</source>
        <translation>P5–P95</translation>
    </message>
    <message>
        <source>P50</source>
        <translation>P50</translation>
    </message>
    <message>
        <source>Nominal plan</source>
        <translation>Nominalplan</translation>
    </message>
    <message>
        <source>Total demand, %1-s mean [kW]</source>
        <translation>Gesamtbedarf, %1-s-Mittel [kW]</translation>
    </message>
    <message>
        <source>P5–P95 of the variants</source>
        <translation>P5–P95 der Varianten</translation>
    </message>
    <message>
        <source>This plan</source>
        <translation>Dieser Plan</translation>
    </message>
    <message>
        <source>Load-duration curve</source>
        <translation>Dauerlinie</translation>
    </message>
    <message>
        <source>Variant %1 cannot be derived: %2</source>
        <translation>Variante %1 lässt sich nicht ableiten: %2</translation>
    </message>
    <message>
        <source>%1 – variant %2</source>
        <translation>%1 – Variante %2</translation>
    </message>
    <message>
        <source>Cycle</source>
        <translation>Zyklus</translation>
    </message>
    <message>
        <source>Energy demand [kWh]</source>
        <translation>Energiebedarf [kWh]</translation>
    </message>
    <message>
        <source>The per-cycle trend appears for a plan of several cycles.</source>
        <translation>Der Verlauf je Zyklus erscheint bei einem Plan aus mehreren Zyklen.</translation>
    </message>
    <message>
        <source>Per Cycle</source>
        <translation>Je Zyklus</translation>
    </message>
    <message>
        <source>Energy demand per cycle</source>
        <translation>Energiebedarf je Zyklus</translation>
    </message>
    <message>
        <source>Peak demand per cycle</source>
        <translation>Spitzenbedarf je Zyklus</translation>
    </message>
</context>
<context>
    <name>lpg::ui::EnsembleTableModel</name>
    <message>
        <source>Duration [s]</source>
        <translation>Dauer [s]</translation>
    </message>
    <message>
        <source>Mean cycle time [s]</source>
        <translation>Mittlere Zykluszeit [s]</translation>
    </message>
    <message>
        <source>Energy demand [kWh]</source>
        <translation>Energiebedarf [kWh]</translation>
    </message>
    <message>
        <source>Energy per hour [kWh/h]</source>
        <translation>Energie je Stunde [kWh/h]</translation>
    </message>
    <message>
        <source>Recoverable [kWh]</source>
        <translation>Rückgewinnbar [kWh]</translation>
    </message>
    <message>
        <source>Peak demand [kW]</source>
        <translation>Spitzenbedarf [kW]</translation>
    </message>
    <message>
        <source>Mean demand [kW]</source>
        <translation>Mittlerer Bedarf [kW]</translation>
    </message>
    <message>
        <source>Adjustments</source>
        <translation>Anpassungen</translation>
    </message>
    <message>
        <source>Warnings</source>
        <translation>Warnungen</translation>
    </message>
    <message>
        <source>%1 energy [kWh]</source>
        <translation>%1 Energie [kWh]</translation>
    </message>
    <message>
        <source>%1: fuel [l/h]</source>
        <translation>%1: Kraftstoff [l/h]</translation>
    </message>
    <message>
        <source>%1: battery [kWh/h]</source>
        <translation>%1: Batterie [kWh/h]</translation>
    </message>
    <message>
        <source>%1: H₂ [kg/h]</source>
        <translation>%1: H₂ [kg/h]</translation>
    </message>
    <message>
        <source>Variant 0 is the nominal plan</source>
        <translation>Variante 0 ist der Nominalplan</translation>
    </message>
    <message>
        <source>Variant</source>
        <translation>Variante</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
</context>
<context>
    <name>lpg::ui::FleetDocument</name>
    <message>
        <source>The scenario could not be computed.</source>
        <translation>Das Szenario konnte nicht berechnet werden.</translation>
    </message>
</context>
<context>
    <name>lpg::ui::FleetLoadChart</name>
    <message>
        <source>Diesel (LHV) [MW]</source>
        <translation>Diesel (Heizwert) [MW]</translation>
    </message>
    <message>
        <source>HVO (LHV) [MW]</source>
        <translation>HVO (Heizwert) [MW]</translation>
    </message>
    <message>
        <source>Grid electricity [MW]</source>
        <translation>Netzstrom [MW]</translation>
    </message>
    <message>
        <source>Hydrogen (LHV) [MW]</source>
        <translation>Wasserstoff (Heizwert) [MW]</translation>
    </message>
    <message>
        <source>Wheel or +/− to zoom, drag or arrow keys to pan, Home or double-click for the whole year</source>
        <translation>Mausrad oder +/− zoomt, Ziehen oder Pfeiltasten verschieben, Pos1 oder Doppelklick zeigt das ganze Jahr</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>%1: %2 MW</source>
        <translation>%1: %2 MW</translation>
    </message>
    <message>
        <source>No fleet scenario is open.
File → Open Scenario… reads a *.lpg-fleet.json file.</source>
        <translation>Kein Flottenszenario geöffnet.
Datei → Szenario öffnen… liest eine *.lpg-fleet.json-Datei.</translation>
    </message>
    <message>
        <source>not used by this fleet in this window</source>
        <translation>in diesem Ausschnitt von der Flotte nicht genutzt</translation>
    </message>
    <message>
        <source>local time (%1), %2</source>
        <translation>Ortszeit (%1), %2</translation>
    </message>
</context>
<context>
    <name>lpg::ui::FleetMixModel</name>
    <message>
        <source>default supply</source>
        <translation>Standard-Versorgung</translation>
    </message>
    <message>
        <source>default drive</source>
        <translation>Standard-Antrieb</translation>
    </message>
    <message>
        <source>Double-click to edit; the other shares of the list are scaled so that they sum to 100 %</source>
        <translation>Doppelklick zum Bearbeiten; die übrigen Anteile der Liste werden so skaliert, dass sie 100 % ergeben</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Powertrain</source>
        <translation>Antriebsstrang</translation>
    </message>
    <message>
        <source>from %1 h for %2 h</source>
        <translation>ab %1 h für %2 h</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>Teil</translation>
    </message>
    <message>
        <source>Plan or powertrain</source>
        <translation>Plan oder Antriebsstrang</translation>
    </message>
    <message>
        <source>Share [%]</source>
        <translation>Anteil [%]</translation>
    </message>
    <message>
        <source>Charging window</source>
        <translation>Ladefenster</translation>
    </message>
    <message>
        <source>%1: a share is a number from 0 to 100 %</source>
        <translation>%1: ein Anteil ist eine Zahl von 0 bis 100 %</translation>
    </message>
    <message>
        <source>Set share of %1 in %2 to %3 %</source>
        <translation>Anteil von %1 in %2 auf %3 % setzen</translation>
    </message>
</context>
<context>
    <name>lpg::ui::FleetTableModel</name>
    <message>
        <source>Double-click to edit (undoable)</source>
        <translation>Doppelklick zum Bearbeiten (rückgängig machbar)</translation>
    </message>
    <message>
        <source>Total</source>
        <translation>Gesamt</translation>
    </message>
    <message>
        <source>Σ %1</source>
        <translation>Σ %1</translation>
    </message>
    <message>
        <source>Class</source>
        <translation>Klasse</translation>
    </message>
    <message>
        <source>Category</source>
        <translation>Kategorie</translation>
    </message>
    <message>
        <source>Machines</source>
        <translation>Maschinen</translation>
    </message>
    <message>
        <source>Hours per year [h]</source>
        <translation>Stunden pro Jahr [h]</translation>
    </message>
    <message>
        <source>Operating hours [h]</source>
        <translation>Betriebsstunden [h]</translation>
    </message>
    <message>
        <source>Diesel [l]</source>
        <translation>Diesel [l]</translation>
    </message>
    <message>
        <source>Diesel [TWh]</source>
        <translation>Diesel [TWh]</translation>
    </message>
    <message>
        <source>HVO [l]</source>
        <translation>HVO [l]</translation>
    </message>
    <message>
        <source>HVO [TWh]</source>
        <translation>HVO [TWh]</translation>
    </message>
    <message>
        <source>Grid [TWh]</source>
        <translation>Netz [TWh]</translation>
    </message>
    <message>
        <source>H₂ [t]</source>
        <translation>H₂ [t]</translation>
    </message>
    <message>
        <source>H₂ [TWh]</source>
        <translation>H₂ [TWh]</translation>
    </message>
    <message>
        <source>CO₂ fossil [t]</source>
        <translation>CO₂ fossil [t]</translation>
    </message>
    <message>
        <source>CO₂ biogenic [t]</source>
        <translation>CO₂ biogen [t]</translation>
    </message>
    <message>
        <source>%1: enter a number ≥ 0</source>
        <translation>%1: bitte eine Zahl ≥ 0 eingeben</translation>
    </message>
    <message>
        <source>Set machines of %1 to %2</source>
        <translation>Maschinen von %1 auf %2 setzen</translation>
    </message>
    <message>
        <source>Set hours per year of %1 to %2 h</source>
        <translation>Stunden pro Jahr von %1 auf %2 h setzen</translation>
    </message>
</context>
<context>
    <name>lpg::ui::FleetWindow</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Mix of the selected class</source>
        <translation>Mix der gewählten Klasse</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open Scenario…</source>
        <translation>Szenario ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Save Scenario</source>
        <translation>Szenario &amp;speichern</translation>
    </message>
    <message>
        <source>Save Scenario &amp;As…</source>
        <translation>Szenario speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Export &amp;Annual Table…</source>
        <translation>&amp;Jahrestabelle exportieren…</translation>
    </message>
    <message>
        <source>Export &amp;Hourly Load Curve…</source>
        <translation>Stündlichen &amp;Lastgang exportieren…</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>S&amp;chließen</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Whole Year</source>
        <translation>Ganzes &amp;Jahr</translation>
    </message>
    <message>
        <source>Fleet</source>
        <translation>Flotte</translation>
    </message>
    <message numerus="yes">
        <source>%n class(es) computed</source>
        <translation>
            <numerusform>%n Klasse berechnet</numerusform>
            <numerusform>%n Klassen berechnet</numerusform>
        </translation>
    </message>
    <message>
        <source>Computing the plans of %1…</source>
        <translation>Die Pläne von %1 werden berechnet…</translation>
    </message>
    <message>
        <source>Open Fleet Scenario</source>
        <translation>Flottenszenario öffnen</translation>
    </message>
    <message>
        <source>Fleet scenarios (*.lpg-fleet.json);;JSON files (*.json)</source>
        <translation>Flottenszenarien (*.lpg-fleet.json);;JSON-Dateien (*.json)</translation>
    </message>
    <message>
        <source>Save Scenario</source>
        <translation>Szenario speichern</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Save Fleet Scenario</source>
        <translation>Flottenszenario speichern</translation>
    </message>
    <message>
        <source>Fleet scenarios (*.lpg-fleet.json)</source>
        <translation>Flottenszenarien (*.lpg-fleet.json)</translation>
    </message>
    <message>
        <source>Export Annual Table</source>
        <translation>Jahrestabelle exportieren</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Wrote %1</source>
        <translation>%1 geschrieben</translation>
    </message>
    <message>
        <source>Export Hourly Load Curve</source>
        <translation>Stündlichen Lastgang exportieren</translation>
    </message>
    <message>
        <source>no scenario</source>
        <translation>kein Szenario</translation>
    </message>
    <message>
        <source>Fleet — %1[*]</source>
        <translation>Flotte — %1[*]</translation>
    </message>
    <message>
        <source>The scenario could not be computed.</source>
        <translation>Das Szenario konnte nicht berechnet werden.</translation>
    </message>
    <message>
        <source>Fleet Scenario</source>
        <translation>Flottenszenario</translation>
    </message>
    <message>
        <source>The scenario could not be computed; nothing was changed.</source>
        <translation>Das Szenario konnte nicht berechnet werden; nichts wurde geändert.</translation>
    </message>
    <message>
        <source>The scenario has unsaved changes. Save them?</source>
        <translation>Das Szenario hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
</context>
<context>
    <name>lpg::ui::LedgerModel</name>
    <message>
        <source>Energy demand during every copy and cycle of the task [kJ]</source>
        <translation>Energiebedarf während aller Kopien und Arbeitsspiele der Aufgabe [kJ]</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Total [kJ]</source>
        <translation>Gesamt [kJ]</translation>
    </message>
    <message>
        <source>%1 [kJ]</source>
        <translation>%1 [kJ]</translation>
    </message>
</context>
<context>
    <name>lpg::ui::MachineEditor</name>
    <message>
        <source>Reset to Preset</source>
        <translation>Auf Vorlage zurücksetzen</translation>
    </message>
    <message>
        <source>Scale to Operating Mass…</source>
        <translation>Auf Einsatzgewicht skalieren…</translation>
    </message>
    <message>
        <source>Discard every parameter change and the scaling: back to the preset</source>
        <translation>Alle Parameteränderungen und die Skalierung verwerfen: zurück zur Vorlage</translation>
    </message>
    <message>
        <source>Derive the machine from its preset for another operating mass (masses × k, lengths × k^(1/3), bores × k^(1/2); model.md §5)</source>
        <translation>Die Maschine aus ihrer Vorlage für ein anderes Einsatzgewicht ableiten (Massen × k, Längen × k^(1/3), Bohrungen × k^(1/2); model.md §5)</translation>
    </message>
    <message>
        <source>Add Block</source>
        <translation>Block hinzufügen</translation>
    </message>
    <message>
        <source>Remove Block</source>
        <translation>Block entfernen</translation>
    </message>
    <message>
        <source>&lt;b&gt;No machine&lt;/b&gt;</source>
        <translation>&lt;b&gt;Keine Maschine&lt;/b&gt;</translation>
    </message>
    <message>
        <source>preset %1</source>
        <translation>Vorlage %1</translation>
    </message>
    <message>
        <source>own parameter set</source>
        <translation>eigener Parametersatz</translation>
    </message>
    <message>
        <source>scaled to %1</source>
        <translation>skaliert auf %1</translation>
    </message>
    <message numerus="yes">
        <source>%n parameter(s) changed (bold)</source>
        <translation>
            <numerusform>%n Parameter geändert (fett)</numerusform>
            <numerusform>%n Parameter geändert (fett)</numerusform>
        </translation>
    </message>
    <message>
        <source>Reset the machine to its preset</source>
        <translation>Maschine auf Vorlage zurücksetzen</translation>
    </message>
    <message>
        <source>Operating mass of the scaled machine [kg].
It is derived from the preset %1 (%2); masses scale with k = m / m_ref, lengths with k^(1/3), cylinder bores with k^(1/2).</source>
        <translation>Einsatzgewicht der skalierten Maschine [kg].
Sie wird aus der Vorlage %1 (%2) abgeleitet; Massen skalieren mit k = m / m_ref, Längen mit k^(1/3), Zylinderbohrungen mit k^(1/2).</translation>
    </message>
    <message>
        <source>Operating mass of the scaled machine [kg] (masses scale with k = m / m_ref, lengths with k^(1/3), cylinder bores with k^(1/2)).</source>
        <translation>Einsatzgewicht der skalierten Maschine [kg] (Massen skalieren mit k = m / m_ref, Längen mit k^(1/3), Zylinderbohrungen mit k^(1/2)).</translation>
    </message>
    <message numerus="yes">
        <source>Your %n parameter change(s) will be replaced by the scaled values (Undo brings them back).</source>
        <translation>
            <numerusform>Ihre %n Parameteränderung wird durch die skalierten Werte ersetzt (Rückgängig stellt sie wieder her).</numerusform>
            <numerusform>Ihre %n Parameteränderungen werden durch die skalierten Werte ersetzt (Rückgängig stellt sie wieder her).</numerusform>
        </translation>
    </message>
    <message>
        <source>Scale to Operating Mass</source>
        <translation>Auf Einsatzgewicht skalieren</translation>
    </message>
    <message>
        <source>Scale the machine to %1</source>
        <translation>Maschine auf %1 skalieren</translation>
    </message>
</context>
<context>
    <name>lpg::ui::MachineParameterModel</name>
    <message>
        <source>symbol %1</source>
        <translation>Symbol %1</translation>
    </message>
    <message>
        <source>no unit</source>
        <translation>ohne Einheit</translation>
    </message>
    <message>
        <source>unit %1</source>
        <translation>Einheit %1</translation>
    </message>
    <message>
        <source>valid %1</source>
        <translation>gültig %1</translation>
    </message>
    <message>
        <source>, whole numbers</source>
        <translation>, ganze Zahlen</translation>
    </message>
    <message>
        <source>one of %1</source>
        <translation>eines von %1</translation>
    </message>
    <message>
        <source>key %1</source>
        <translation>Schlüssel %1</translation>
    </message>
    <message numerus="yes">
        <source>%n block(s), %1</source>
        <translation>
            <numerusform>%n Block, %1</numerusform>
            <numerusform>%n Blöcke, %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
</context>
<context>
    <name>lpg::ui::MainWindow</name>
    <message>
        <source>Working Tasks</source>
        <translation>Arbeitsaufgaben</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Maschine</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Stellung</translation>
    </message>
    <message>
        <source>Plan Check</source>
        <translation>Planprüfung</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <source>&lt;opened plan&gt;</source>
        <translation>&lt;geöffneter Plan&gt;</translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>A new, empty plan on the current machine</source>
        <translation>Ein neuer, leerer Plan für die aktuelle Maschine</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Examples</source>
        <translation>Beis&amp;piele</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Import Paper Listing…</source>
        <translation>Listing aus dem Paper &amp;importieren…</translation>
    </message>
    <message>
        <source>E&amp;xport CSV Report…</source>
        <translation>CSV-Bericht e&amp;xportieren…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>Select &amp;All Tasks</source>
        <translation>&amp;Alle Aufgaben auswählen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Charts</source>
        <translation>Dia&amp;gramme</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About LPG</source>
        <translation>Ü&amp;ber LPG</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>%1[*] — LPG</source>
        <translation>%1[*] — LPG</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>%1 adjusted, %2 warning(s), %3 error(s)</source>
        <translation>%1 angepasst, %2 Warnung(en), %3 Fehler</translation>
    </message>
    <message>
        <source>Not computed: %1</source>
        <translation>Nicht berechnet: %1</translation>
    </message>
    <message>
        <source>Cycle %1 · %2 cycle(s) · %3 samples at %4 · %5</source>
        <translation>Spielzeit %1 · %2 Arbeitsspiel(e) · %3 Abtastwerte, Schrittweite %4 · %5</translation>
    </message>
    <message>
        <source>About LPG</source>
        <translation>Über LPG</translation>
    </message>
    <message>
        <source>&amp;Model Documentation</source>
        <translation>&amp;Modelldokumentation</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>System Default</source>
        <translation>Systemvorgabe</translation>
    </message>
    <message>
        <source>The language changes when LPG is started next.</source>
        <translation>Die Sprache wechselt beim nächsten Start von LPG.</translation>
    </message>
    <message>
        <source>Model Documentation</source>
        <translation>Modelldokumentation</translation>
    </message>
    <message>
        <source>Plan &amp;Settings…</source>
        <translation>&amp;Planeinstellungen…</translation>
    </message>
    <message>
        <source>Task Parameters</source>
        <translation>Aufgabenparameter</translation>
    </message>
    <message>
        <source>&amp;Task Parameters</source>
        <translation>&amp;Aufgabenparameter</translation>
    </message>
    <message>
        <source>Surface, grade, implement, soil … of the selected task</source>
        <translation>Untergrund, Steigung, Gerät, Boden … der gewählten Aufgabe</translation>
    </message>
    <message>
        <source>Powertrain Variants</source>
        <translation>Antriebsstrang-Varianten</translation>
    </message>
    <message>
        <source>Powertrain</source>
        <translation>Antriebsstrang</translation>
    </message>
    <message>
        <source>Hydraulic supply, prime mover and the variants to compare</source>
        <translation>Hydraulikversorgung, Primärantrieb und die Varianten zum Vergleich</translation>
    </message>
    <message>
        <source>P&amp;owertrain</source>
        <translation>An&amp;triebsstrang</translation>
    </message>
    <message>
        <source>Energy Flows</source>
        <translation>Energieflüsse</translation>
    </message>
    <message>
        <source>Export &amp;Report…</source>
        <translation>PDF-Be&amp;richt exportieren…</translation>
    </message>
    <message>
        <source>Ensemble</source>
        <translation>Ensemble</translation>
    </message>
    <message>
        <source>Ensemble of %1 variants: P5–P95 and P50 of the total demand (%2-s means)</source>
        <translation>Ensemble aus %1 Varianten: P5–P95 und P50 des Gesamtbedarfs (%2-s-Mittel)</translation>
    </message>
    <message>
        <source>&amp;Fleet Scenario…</source>
        <translation>&amp;Flottenszenario…</translation>
    </message>
    <message>
        <source>A region&apos;s fleet: annual energy per carrier and the hourly load curve</source>
        <translation>Die Flotte einer Region: Jahresenergie je Energieträger und der stündliche Lastgang</translation>
    </message>
    <message>
        <source>Open Fleet Scenario</source>
        <translation>Flottenszenario öffnen</translation>
    </message>
    <message>
        <source>Fleet scenarios (*.lpg-fleet.json);;JSON files (*.json)</source>
        <translation>Flottenszenarien (*.lpg-fleet.json);;JSON-Dateien (*.json)</translation>
    </message>
</context>
<context>
    <name>lpg::ui::PlanDocument</name>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
</context>
<context>
    <name>lpg::ui::PlanEditor</name>
    <message>
        <source>Drop a function from the working-task selector here to add it</source>
        <translation>Eine Funktion aus der Arbeitsaufgaben-Auswahl hier ablegen, um sie hinzuzufügen</translation>
    </message>
    <message>
        <source>&amp;Add Task</source>
        <translation>Aufgabe &amp;hinzufügen</translation>
    </message>
    <message>
        <source>Add a task after the selection, continuing where the plan is</source>
        <translation>Eine Aufgabe nach der Auswahl hinzufügen, die am aktuellen Stand des Plans anschließt</translation>
    </message>
    <message>
        <source>D&amp;uplicate</source>
        <translation>&amp;Duplizieren</translation>
    </message>
    <message>
        <source>Duplicate the selected tasks</source>
        <translation>Die ausgewählten Aufgaben duplizieren</translation>
    </message>
    <message>
        <source>&amp;Delete Tasks</source>
        <translation>Aufgaben &amp;löschen</translation>
    </message>
    <message>
        <source>Delete the selected tasks</source>
        <translation>Die ausgewählten Aufgaben löschen</translation>
    </message>
    <message>
        <source>Move &amp;Up</source>
        <translation>Nach &amp;oben verschieben</translation>
    </message>
    <message>
        <source>Move the selected tasks up</source>
        <translation>Die ausgewählten Aufgaben nach oben verschieben</translation>
    </message>
    <message>
        <source>Move Do&amp;wn</source>
        <translation>Nach &amp;unten verschieben</translation>
    </message>
    <message>
        <source>Move the selected tasks down</source>
        <translation>Die ausgewählten Aufgaben nach unten verschieben</translation>
    </message>
    <message>
        <source>&amp;Copy</source>
        <translation>&amp;Kopieren</translation>
    </message>
    <message>
        <source>Copy the selected tasks (as spreadsheet rows and as JSON)</source>
        <translation>Die ausgewählten Aufgaben kopieren (als Tabellenzeilen und als JSON)</translation>
    </message>
    <message>
        <source>Cu&amp;t</source>
        <translation>Aus&amp;schneiden</translation>
    </message>
    <message>
        <source>Cut the selected tasks</source>
        <translation>Die ausgewählten Aufgaben ausschneiden</translation>
    </message>
    <message>
        <source>&amp;Paste</source>
        <translation>&amp;Einfügen</translation>
    </message>
    <message>
        <source>Insert tasks from the clipboard (spreadsheet rows or JSON) after the selection</source>
        <translation>Aufgaben aus der Zwischenablage (Tabellenzeilen oder JSON) nach der Auswahl einfügen</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message numerus="yes">
        <source>Duplicate %n task(s)</source>
        <translation>
            <numerusform>%n Aufgabe duplizieren</numerusform>
            <numerusform>%n Aufgaben duplizieren</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Copied %n task(s)</source>
        <translation>
            <numerusform>%n Aufgabe kopiert</numerusform>
            <numerusform>%n Aufgaben kopiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Paste Tasks</source>
        <translation>Aufgaben einfügen</translation>
    </message>
    <message>
        <source>The clipboard does not hold tasks LPG can paste:

%1

LPG pastes spreadsheet rows with the columns %2, or a JSON list of task objects.</source>
        <translation>Die Zwischenablage enthält keine Aufgaben, die LPG einfügen kann:

%1

LPG fügt Tabellenzeilen mit den Spalten %2 oder eine JSON-Liste von Aufgabenobjekten ein.</translation>
    </message>
    <message numerus="yes">
        <source>Paste %n task(s)</source>
        <translation>
            <numerusform>%n Aufgabe einfügen</numerusform>
            <numerusform>%n Aufgaben einfügen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Pasted %n task(s)</source>
        <translation>
            <numerusform>%n Aufgabe eingefügt</numerusform>
            <numerusform>%n Aufgaben eingefügt</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lpg::ui::PlanSettingsDialog</name>
    <message>
        <source>Plan Settings</source>
        <translation>Planeinstellungen</translation>
    </message>
    <message>
        <source>Title of the plan, shown in the window and the reports (&quot;name&quot;)</source>
        <translation>Titel des Plans, im Fenster und in den Berichten angezeigt (&quot;name&quot;)</translation>
    </message>
    <message>
        <source>Sample interval Δt of the output grid, 0.0001 … 1 s (&quot;sample_interval_s&quot;)</source>
        <translation>Abtastintervall Δt des Ausgaberasters, 0,0001 … 1 s (&quot;sample_interval_s&quot;)</translation>
    </message>
    <message>
        <source>Ramp fraction used when a task&apos;s own ramp cannot reach its target, (0, 0.5] (&quot;default_ramp&quot;)</source>
        <translation>Rampenanteil, der gilt, wenn die Rampe einer Aufgabe ihr Ziel nicht erreichen kann, (0, 0,5] (&quot;default_ramp&quot;)</translation>
    </message>
    <message>
        <source>How many times the whole task list runs, 1 … 1 000 000 (&quot;cycle_repeats&quot;): an 8-hour shift of a 31-s cycle is 929</source>
        <translation>Wie oft die ganze Aufgabenliste abläuft, 1 … 1 000 000 (&quot;cycle_repeats&quot;): eine 8-Stunden-Schicht mit einem 31-s-Arbeitsspiel sind 929</translation>
    </message>
    <message>
        <source>Quasi-static (joint torques from gravity)</source>
        <translation>Quasistatisch (Gelenkmomente aus der Schwerkraft)</translation>
    </message>
    <message>
        <source>Rigid body (two-link dynamics)</source>
        <translation>Starrkörper (Zweigelenk-Dynamik)</translation>
    </message>
    <message>
        <source>How the joint torques are computed (&quot;dynamics&quot;, model.md §4.2)</source>
        <translation>Wie die Gelenkmomente berechnet werden (&quot;dynamics&quot;, model.md §4.2)</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>Sample &amp;interval Δt:</source>
        <translation>Abtast&amp;intervall Δt:</translation>
    </message>
    <message>
        <source>Default &amp;ramp:</source>
        <translation>Standard-&amp;Rampe:</translation>
    </message>
    <message>
        <source>&amp;Cycle repeats:</source>
        <translation>&amp;Wiederholungen des Arbeitsspiels:</translation>
    </message>
    <message>
        <source>&amp;Dynamics:</source>
        <translation>&amp;Dynamik:</translation>
    </message>
    <message>
        <source>Initial pose (t = 0)</source>
        <translation>Ausgangsstellung (t = 0)</translation>
    </message>
    <message>
        <source>Value of %1 (%2) at t = 0 (&quot;initial_pose&quot;); the machine&apos;s default is %3</source>
        <translation>Wert von %1 (%2) bei t = 0 (&quot;initial_pose&quot;); die Vorgabe der Maschine ist %3</translation>
    </message>
    <message>
        <source>= %1 of operation (cycle %2)</source>
        <translation>= %1 Betrieb (Arbeitsspiel %2)</translation>
    </message>
</context>
<context>
    <name>lpg::ui::PlanTableDelegate</name>
    <message>
        <source>Set duration D [s], &gt; 0</source>
        <translation>Vorgegebene Dauer D [s], &gt; 0</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>Set peak speed, &gt; 0</source>
        <translation>Vorgegebene Spitzengeschwindigkeit, &gt; 0</translation>
    </message>
    <message>
        <source>Ramp fraction r of D for each ramp, 0 &lt; r ≤ 0.5; auto = derived</source>
        <translation>Rampenanteil r von D je Rampe, 0 &lt; r ≤ 0,5; auto = abgeleitet</translation>
    </message>
    <message>
        <source>keep</source>
        <translation>beibehalten</translation>
    </message>
    <message>
        <source>Payload from the task&apos;s start on [kg]; keep = unchanged</source>
        <translation>Nutzlast ab Beginn der Aufgabe [kg]; beibehalten = unverändert</translation>
    </message>
</context>
<context>
    <name>lpg::ui::PlanTableModel</name>
    <message>
        <source>No plan-check messages for this task.</source>
        <translation>Keine Meldungen der Planprüfung für diese Aufgabe.</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>append</source>
        <translation>anschließend</translation>
    </message>
    <message>
        <source>simultaneous</source>
        <translation>gleichzeitig</translation>
    </message>
    <message>
        <source>at %1</source>
        <translation>bei %1</translation>
    </message>
    <message>
        <source>auto (%1)</source>
        <translation>auto (%1)</translation>
    </message>
    <message>
        <source>keep</source>
        <translation>beibehalten</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a task of this machine</source>
        <translation>„%1“ ist keine Aufgabe dieser Maschine</translation>
    </message>
    <message>
        <source>No load given: the payload stays as the previous task left it.</source>
        <translation>Keine Last angegeben: Die Nutzlast bleibt, wie die vorherige Aufgabe sie hinterlassen hat.</translation>
    </message>
    <message>
        <source>No ramp given: derived from duration, distance and velocity.</source>
        <translation>Keine Rampe angegeben: aus Dauer, Weg und Geschwindigkeit abgeleitet.</translation>
    </message>
    <message>
        <source>Task %1</source>
        <translation>Aufgabe %1</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Duration
[s]</source>
        <translation>Dauer
[s]</translation>
    </message>
    <message>
        <source>From</source>
        <translation>Von</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Bis</translation>
    </message>
    <message>
        <source>v max</source>
        <translation>v max</translation>
    </message>
    <message>
        <source>Ramp</source>
        <translation>Rampe</translation>
    </message>
    <message>
        <source>Load
[kg]</source>
        <translation>Last
[kg]</translation>
    </message>
    <message>
        <source>Repeats</source>
        <translation>Wdh.</translation>
    </message>
    <message>
        <source>Starts
[s]</source>
        <translation>Beginn
[s]</translation>
    </message>
    <message>
        <source>Ends
[s]</source>
        <translation>Ende
[s]</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>Operational function of the machine</source>
        <translation>Arbeitsfunktion der Maschine</translation>
    </message>
    <message>
        <source>time_ini: &quot;append&quot; starts when all earlier tasks have ended, &quot;simultaneous&quot; together with the previous task, or at a time [s] within the cycle</source>
        <translation>time_ini: „anschließend“ beginnt, wenn alle früheren Aufgaben beendet sind, „gleichzeitig“ zusammen mit der vorherigen Aufgabe, sonst zu einem Zeitpunkt [s] im Arbeitsspiel</translation>
    </message>
    <message>
        <source>Set duration D [s]; LPG extends it when the motion needs longer</source>
        <translation>Vorgegebene Dauer D [s]; LPG verlängert sie, wenn die Bewegung länger braucht</translation>
    </message>
    <message>
        <source>value_ini: start value of the joint [° for joints, m for travel]</source>
        <translation>value_ini: Startwert des Gelenks [° für Gelenke, m für Fahrbewegungen]</translation>
    </message>
    <message>
        <source>value_fin: end value of the joint [° for joints, m for travel]</source>
        <translation>value_fin: Endwert des Gelenks [° für Gelenke, m für Fahrbewegungen]</translation>
    </message>
    <message>
        <source>Set peak speed [°/s for joints, m/s for travel]</source>
        <translation>Vorgegebene Spitzengeschwindigkeit [°/s für Gelenke, m/s für Fahrbewegungen]</translation>
    </message>
    <message>
        <source>&quot;ramp %&quot;: fraction r of D for each ramp, 0 &lt; r ≤ 0.5 [–]; auto = derived from D, distance and speed</source>
        <translation>„ramp %“: Anteil r von D je Rampe, 0 &lt; r ≤ 0,5 [–]; auto = aus D, Weg und Geschwindigkeit abgeleitet</translation>
    </message>
    <message>
        <source>Payload from the task&apos;s start on [kg]; keep = unchanged</source>
        <translation>Nutzlast ab Beginn der Aufgabe [kg]; beibehalten = unverändert</translation>
    </message>
    <message>
        <source>task_repeats: copies of the task in a row</source>
        <translation>task_repeats: Kopien der Aufgabe hintereinander</translation>
    </message>
    <message>
        <source>Scheduled start of the first copy in the first cycle [s] (computed)</source>
        <translation>Geplanter Beginn der ersten Kopie im ersten Arbeitsspiel [s] (berechnet)</translation>
    </message>
    <message>
        <source>Scheduled end of the last copy in the first cycle [s] (computed)</source>
        <translation>Geplantes Ende der letzten Kopie im ersten Arbeitsspiel [s] (berechnet)</translation>
    </message>
    <message>
        <source>Plan check: hover a row&apos;s icon for its messages</source>
        <translation>Planprüfung: Mauszeiger auf das Symbol einer Zeile zeigt ihre Meldungen</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>%1 hinzufügen</translation>
    </message>
    <message numerus="yes">
        <source>Insert %n task(s)</source>
        <translation>
            <numerusform>%n Aufgabe einfügen</numerusform>
            <numerusform>%n Aufgaben einfügen</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lpg::ui::PoseView</name>
    <message>
        <source>&amp;Play</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <source>Play the visible time window in real time (Ctrl+Space)</source>
        <translation>Das sichtbare Zeitfenster in Echtzeit abspielen (Strg+Leertaste)</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <source>Playback speed (× real time)</source>
        <translation>Abspielgeschwindigkeit (× Echtzeit)</translation>
    </message>
    <message>
        <source>Time shown in the pose view</source>
        <translation>In der Stellungsansicht gezeigte Zeit</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>%1 %2 = %3</source>
        <translation>%1 %2 = %3</translation>
    </message>
    <message>
        <source>Payload %1</source>
        <translation>Nutzlast %1</translation>
    </message>
    <message>
        <source>t = %1</source>
        <translation>t = %1</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>No pose: the plan has errors (see the plan check).</source>
        <translation>Keine Stellung: Der Plan enthält Fehler (siehe Planprüfung).</translation>
    </message>
    <message>
        <source>Top view</source>
        <translation>Draufsicht</translation>
    </message>
</context>
<context>
    <name>lpg::ui::PowertrainPanel</name>
    <message>
        <source>Add Default Powertrain</source>
        <translation>Standard-Antriebsstrang hinzufügen</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>Hinzufügen…</translation>
    </message>
    <message>
        <source>Duplicate</source>
        <translation>Duplizieren</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>Umbenennen…</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>Remove Powertrain</source>
        <translation>Antriebsstrang entfernen</translation>
    </message>
    <message>
        <source>Compute the plan through the machine type&apos;s default hydraulic supply and prime mover (undoable)</source>
        <translation>Den Plan über die Standard-Hydraulikversorgung und den Standard-Primärantrieb des Maschinentyps berechnen (rückgängig machbar)</translation>
    </message>
    <message>
        <source>The variants computed on the same cycle; the first is the reference of the savings. Double-click to rename.</source>
        <translation>Die auf demselben Zyklus berechneten Varianten; die erste ist die Referenz der Einsparungen. Doppelklick zum Umbenennen.</translation>
    </message>
    <message>
        <source>Add a variant with its own supply and drive to compare</source>
        <translation>Eine Variante mit eigener Versorgung und eigenem Antrieb zum Vergleich hinzufügen</translation>
    </message>
    <message>
        <source>Add a copy of the selected variant</source>
        <translation>Eine Kopie der ausgewählten Variante hinzufügen</translation>
    </message>
    <message>
        <source>Rename the selected variant</source>
        <translation>Die ausgewählte Variante umbenennen</translation>
    </message>
    <message>
        <source>Remove the selected variant from the comparison</source>
        <translation>Die ausgewählte Variante aus dem Vergleich entfernen</translation>
    </message>
    <message>
        <source>Compute the plan at the actuators only, without supply and prime mover (undoable)</source>
        <translation>Den Plan nur an den Antrieben berechnen, ohne Versorgung und Primärantrieb (rückgängig machbar)</translation>
    </message>
    <message>
        <source>Duplicate Variant</source>
        <translation>Variante duplizieren</translation>
    </message>
    <message>
        <source>Remove Variant</source>
        <translation>Variante entfernen</translation>
    </message>
    <message>
        <source>&lt;b&gt;Variants&lt;/b&gt;</source>
        <translation>&lt;b&gt;Varianten&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;No powertrain&lt;/b&gt;: the plan is computed at the actuators.&lt;br&gt;&lt;br&gt;Add the machine type&apos;s default powertrain (%1) to compute the hydraulic supply and the prime mover: fuel, battery or hydrogen per hour and per shift, and variants to compare.</source>
        <translation>&lt;b&gt;Kein Antriebsstrang&lt;/b&gt;: Der Plan wird an den Antrieben berechnet.&lt;br&gt;&lt;br&gt;Fügen Sie den Standard-Antriebsstrang des Maschinentyps (%1) hinzu, um Hydraulikversorgung und Primärantrieb zu berechnen: Kraftstoff, Batterie oder Wasserstoff je Stunde und je Schicht, und Varianten zum Vergleich.</translation>
    </message>
    <message>
        <source>&lt;b&gt;No powertrain&lt;/b&gt;: the plan is computed at the actuators. This machine type has no default powertrain.</source>
        <translation>&lt;b&gt;Kein Antriebsstrang&lt;/b&gt;: Der Plan wird an den Antrieben berechnet. Dieser Maschinentyp hat keinen Standard-Antriebsstrang.</translation>
    </message>
    <message>
        <source>(reference)</source>
        <translation>(Referenz)</translation>
    </message>
    <message>
        <source>Variant “%1”: %2</source>
        <translation>Variante „%1“: %2</translation>
    </message>
    <message>
        <source>&lt;b&gt;Powertrain with errors&lt;/b&gt;&lt;br&gt;The plan is computed at the actuators until they are fixed in the plan file, or the powertrain is removed.</source>
        <translation>&lt;b&gt;Antriebsstrang mit Fehlern&lt;/b&gt;&lt;br&gt;Der Plan wird an den Antrieben berechnet, bis sie in der Plandatei behoben sind oder der Antriebsstrang entfernt ist.</translation>
    </message>
    <message>
        <source>from the default of the %1 (%2)</source>
        <translation>aus dem Standard für %1 (%2)</translation>
    </message>
    <message numerus="yes">
        <source>%n parameter(s) changed (bold)</source>
        <translation>
            <numerusform>%n Parameter geändert (fett)</numerusform>
            <numerusform>%n Parameter geändert (fett)</numerusform>
        </translation>
    </message>
    <message>
        <source>ideal: no losses (an upper bound)</source>
        <translation>ideal: keine Verluste (eine obere Schranke)</translation>
    </message>
    <message>
        <source>Add the default powertrain</source>
        <translation>Standard-Antriebsstrang hinzufügen</translation>
    </message>
    <message>
        <source>Remove the powertrain</source>
        <translation>Antriebsstrang entfernen</translation>
    </message>
    <message>
        <source>The plan has no powertrain to add a variant to.</source>
        <translation>Der Plan hat keinen Antriebsstrang, zu dem eine Variante hinzukommen könnte.</translation>
    </message>
    <message>
        <source>Add the variant %1</source>
        <translation>Variante %1 hinzufügen</translation>
    </message>
    <message>
        <source>Select the variant to duplicate.</source>
        <translation>Wählen Sie die Variante, die dupliziert werden soll.</translation>
    </message>
    <message>
        <source>Duplicate the variant %1</source>
        <translation>Variante %1 duplizieren</translation>
    </message>
    <message>
        <source>Select the variant to rename.</source>
        <translation>Wählen Sie die Variante, die umbenannt werden soll.</translation>
    </message>
    <message>
        <source>Rename the variant %1 to %2</source>
        <translation>Variante %1 in %2 umbenennen</translation>
    </message>
    <message>
        <source>Select the variant to remove.</source>
        <translation>Wählen Sie die Variante, die entfernt werden soll.</translation>
    </message>
    <message>
        <source>The only variant cannot be removed: use Remove Powertrain to compute the plan at the actuators.</source>
        <translation>Die einzige Variante kann nicht entfernt werden: Mit „Antriebsstrang entfernen“ wird der Plan an den Antrieben berechnet.</translation>
    </message>
    <message>
        <source>Remove the variant %1</source>
        <translation>Variante %1 entfernen</translation>
    </message>
    <message>
        <source>Add Variant</source>
        <translation>Variante hinzufügen</translation>
    </message>
    <message>
        <source>Hydraulic supply:</source>
        <translation>Hydraulikversorgung:</translation>
    </message>
    <message>
        <source>Prime mover:</source>
        <translation>Primärantrieb:</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Rename Variant</source>
        <translation>Variante umbenennen</translation>
    </message>
    <message>
        <source>Name of the variant:</source>
        <translation>Name der Variante:</translation>
    </message>
</context>
<context>
    <name>lpg::ui::PowertrainParameterModel</name>
    <message>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <source>symbol %1</source>
        <translation>Symbol %1</translation>
    </message>
    <message>
        <source>no unit</source>
        <translation>ohne Einheit</translation>
    </message>
    <message>
        <source>unit %1</source>
        <translation>Einheit %1</translation>
    </message>
    <message>
        <source>valid %1</source>
        <translation>gültig %1</translation>
    </message>
    <message>
        <source>0 = auto</source>
        <translation>0 = auto</translation>
    </message>
    <message>
        <source>one of %1</source>
        <translation>eines von %1</translation>
    </message>
    <message>
        <source>key %1</source>
        <translation>Schlüssel %1</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Change %1 of %2</source>
        <translation>%1 von %2 ändern</translation>
    </message>
</context>
<context>
    <name>lpg::ui::ReportExporter</name>
    <message>
        <source>Could not export %1:

%2</source>
        <translation>%1 konnte nicht exportiert werden:

%2</translation>
    </message>
    <message>
        <source>Writing %1 …</source>
        <translation>%1 wird geschrieben …</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export CSV Report</source>
        <translation>CSV-Bericht exportieren</translation>
    </message>
    <message>
        <source>Exported %1 and %2</source>
        <translation>%1 und %2 exportiert</translation>
    </message>
    <message>
        <source>CSV, comma-separated, decimal point (*.csv)</source>
        <translation>CSV, kommagetrennt, Dezimalpunkt (*.csv)</translation>
    </message>
    <message>
        <source>CSV for German spreadsheets, semicolon, decimal comma (*.csv)</source>
        <translation>CSV für deutsche Tabellenkalkulation, Semikolon, Dezimalkomma (*.csv)</translation>
    </message>
    <message>
        <source>Wrote %1 (%2 rows)</source>
        <translation>%1 geschrieben (%2 Zeilen)</translation>
    </message>
</context>
<context>
    <name>lpg::ui::ReportPdf</name>
    <message>
        <source>Cycle time</source>
        <translation>Spielzeit</translation>
    </message>
    <message>
        <source>Cycles</source>
        <translation>Arbeitsspiele</translation>
    </message>
    <message>
        <source>Plan duration</source>
        <translation>Plandauer</translation>
    </message>
    <message>
        <source>Energy demand (plan)</source>
        <translation>Energiebedarf (Plan)</translation>
    </message>
    <message>
        <source>Energy per cycle</source>
        <translation>Energie pro Arbeitsspiel</translation>
    </message>
    <message>
        <source>Recoverable energy (plan)</source>
        <translation>Rückgewinnbare Energie (Plan)</translation>
    </message>
    <message>
        <source>Mean total demand</source>
        <translation>Mittlerer Gesamtbedarf</translation>
    </message>
    <message>
        <source>Energy per operating hour</source>
        <translation>Energie pro Betriebsstunde</translation>
    </message>
    <message>
        <source>Peak total demand</source>
        <translation>Maximaler Gesamtbedarf</translation>
    </message>
    <message>
        <source>Time of the peak total demand</source>
        <translation>Zeitpunkt des maximalen Gesamtbedarfs</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>Kennwert</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Hydraulic supply</source>
        <translation>Hydraulikversorgung</translation>
    </message>
    <message>
        <source>Prime mover and carrier</source>
        <translation>Antriebsmaschine und Energieträger</translation>
    </message>
    <message>
        <source>Per hour of work</source>
        <translation>Je Arbeitsstunde</translation>
    </message>
    <message>
        <source>Fuel</source>
        <translation>Kraftstoff</translation>
    </message>
    <message>
        <source>Fuel (mass)</source>
        <translation>Kraftstoff (Masse)</translation>
    </message>
    <message>
        <source>CO₂, fossil</source>
        <translation>CO₂, fossil</translation>
    </message>
    <message>
        <source>CO₂, biogenic</source>
        <translation>CO₂, biogen</translation>
    </message>
    <message>
        <source>Battery, at the terminals</source>
        <translation>Batterie, an den Klemmen</translation>
    </message>
    <message>
        <source>Battery, chemical</source>
        <translation>Batterie, chemisch</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>Hydrogen</source>
        <translation>Wasserstoff</translation>
    </message>
    <message>
        <source>Hydrogen, SoC-corrected</source>
        <translation>Wasserstoff, ladezustandskorrigiert</translation>
    </message>
    <message>
        <source>Prime-mover power, mean</source>
        <translation>Leistung der Antriebsmaschine, Mittel</translation>
    </message>
    <message>
        <source>Prime-mover power, peak</source>
        <translation>Leistung der Antriebsmaschine, Spitze</translation>
    </message>
    <message>
        <source>Engine load factor</source>
        <translation>Lastfaktor des Motors</translation>
    </message>
    <message>
        <source>Per shift (%1)</source>
        <translation>Je Schicht (%1)</translation>
    </message>
    <message>
        <source>Battery, beginning of life</source>
        <translation>Batterie, Lebensdaueranfang</translation>
    </message>
    <message>
        <source>Battery, end of life</source>
        <translation>Batterie, Lebensdauerende</translation>
    </message>
    <message>
        <source>Battery mass</source>
        <translation>Batteriemasse</translation>
    </message>
    <message>
        <source>Battery volume</source>
        <translation>Batterievolumen</translation>
    </message>
    <message>
        <source>C-rate, peak</source>
        <translation>C-Rate, Spitze</translation>
    </message>
    <message>
        <source>C-rate, 60 s mean</source>
        <translation>C-Rate, 60-s-Mittel</translation>
    </message>
    <message>
        <source>State of charge, minimum</source>
        <translation>Ladezustand, Minimum</translation>
    </message>
    <message>
        <source>Fuel-cell rating</source>
        <translation>Nennleistung der Brennstoffzelle</translation>
    </message>
    <message>
        <source>Hydrogen tank mass</source>
        <translation>Masse des Wasserstofftanks</translation>
    </message>
    <message>
        <source>Hydrogen tank volume</source>
        <translation>Volumen des Wasserstofftanks</translation>
    </message>
    <message>
        <source>Per cycle</source>
        <translation>Je Arbeitsspiel</translation>
    </message>
    <message>
        <source>Energy carrier</source>
        <translation>Energieträger</translation>
    </message>
    <message>
        <source>Work</source>
        <translation>Arbeit</translation>
    </message>
    <message>
        <source>Recoverable</source>
        <translation>Rückgewinnbar</translation>
    </message>
    <message>
        <source>Recovered</source>
        <translation>Zurückgewonnen</translation>
    </message>
    <message>
        <source>Auxiliaries</source>
        <translation>Nebenverbraucher</translation>
    </message>
    <message>
        <source>Standby</source>
        <translation>Bereitschaft</translation>
    </message>
    <message>
        <source>Savings against %1</source>
        <translation>Einsparung gegenüber %1</translation>
    </message>
    <message>
        <source>The computation did not finish.</source>
        <translation>Die Berechnung ist nicht fertig geworden.</translation>
    </message>
    <message>
        <source>The plan has errors (see the plan check): there is nothing to report.</source>
        <translation>Der Plan hat Fehler (siehe Planprüfung): es gibt nichts zu berichten.</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>LPG report — %1</source>
        <translation>LPG-Bericht — %1</translation>
    </message>
    <message>
        <source>no machine</source>
        <translation>keine Maschine</translation>
    </message>
    <message>
        <source>Load profile study</source>
        <translation>Lastprofilstudie</translation>
    </message>
    <message>
        <source>Machine: %1 (%2%3)</source>
        <translation>Maschine: %1 (%2%3)</translation>
    </message>
    <message>
        <source>, preset %1</source>
        <translation>, Vorlage %1</translation>
    </message>
    <message>
        <source>Plan file: %1</source>
        <translation>Plandatei: %1</translation>
    </message>
    <message>
        <source>Created: %1</source>
        <translation>Erstellt: %1</translation>
    </message>
    <message>
        <source>LPG %1</source>
        <translation>LPG %1</translation>
    </message>
    <message>
        <source>The method follows: S. Kapustyan, P. Tetey, T. Grube, J. Linssen: Development of a Load Profile Generator for Non-road Mobile Machinery. Forschungszentrum Jülich GmbH, Institute of Climate and Energy Systems (ICE-2), and Technische Hochschule Mittelhessen, CCCE.</source>
        <translation>Die Methode folgt: S. Kapustyan, P. Tetey, T. Grube, J. Linssen: Development of a Load Profile Generator for Non-road Mobile Machinery. Forschungszentrum Jülich GmbH, Institute of Climate and Energy Systems (ICE-2), und Technische Hochschule Mittelhessen, CCCE.</translation>
    </message>
    <message>
        <source>1. The plan: settings and tasks</source>
        <translation>1. Der Plan: Einstellungen und Aufgaben</translation>
    </message>
    <message>
        <source>2. The machine&apos;s parameters</source>
        <translation>2. Die Parameter der Maschine</translation>
    </message>
    <message>
        <source>3. Charts</source>
        <translation>3. Diagramme</translation>
    </message>
    <message>
        <source>4. Summary</source>
        <translation>4. Zusammenfassung</translation>
    </message>
    <message>
        <source>5. Powertrain variants</source>
        <translation>5. Antriebsstrangvarianten</translation>
    </message>
    <message>
        <source>6. Energy flows</source>
        <translation>6. Energieflüsse</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Inhalt</translation>
    </message>
    <message>
        <source>1. The plan</source>
        <translation>1. Der Plan</translation>
    </message>
    <message>
        <source>Setting</source>
        <translation>Einstellung</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Sample interval Δt</source>
        <translation>Abtastintervall Δt</translation>
    </message>
    <message>
        <source>Default ramp</source>
        <translation>Standardrampe</translation>
    </message>
    <message>
        <source>Cycle repeats</source>
        <translation>Wiederholungen des Arbeitsspiels</translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation>Aufgaben</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Abtastwerte</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>2. The machine</source>
        <translation>2. Die Maschine</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Schlüssel</translation>
    </message>
    <message>
        <source>blocks: %1, mass %2</source>
        <translation>Blöcke: %1, Masse %2</translation>
    </message>
    <message>
        <source>The computed profile from %1 to %2, as the chart panel shows it.</source>
        <translation>Das berechnete Profil von %1 bis %2, wie es die Diagrammansicht zeigt.</translation>
    </message>
    <message>
        <source>Peak demand</source>
        <translation>Spitzenbedarf</translation>
    </message>
    <message>
        <source>at</source>
        <translation>bei</translation>
    </message>
    <message>
        <source>Mean demand</source>
        <translation>Mittl. Bedarf</translation>
    </message>
    <message>
        <source>Energy demand</source>
        <translation>Energiebedarf</translation>
    </message>
    <message>
        <source>Net work</source>
        <translation>Nettoarbeit</translation>
    </message>
    <message>
        <source>Peak force</source>
        <translation>Spitzenkraft</translation>
    </message>
    <message>
        <source>Peak pressure</source>
        <translation>Spitzendruck</translation>
    </message>
    <message>
        <source>Peak torque</source>
        <translation>Spitzenmoment</translation>
    </message>
    <message>
        <source>Actuator</source>
        <translation>Aktor</translation>
    </message>
    <message>
        <source>%1
[%2]</source>
        <translation>%1
[%2]</translation>
    </message>
    <message>
        <source>Per cycle, from the energy carrier on the left to the work and every loss on the right; the recovered energy loops back over the top.</source>
        <translation>Je Arbeitsspiel, vom Energieträger links bis zur Arbeit und zu jedem Verlust rechts; die zurückgewonnene Energie läuft oben herum zurück.</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>LPG %1 · %2</source>
        <translation>LPG %1 · %2</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>Export Report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>PDF document (*.pdf)</source>
        <translation>PDF-Dokument (*.pdf)</translation>
    </message>
    <message>
        <source>Exported the report to %1 (%2 pages)</source>
        <translation>Bericht nach %1 exportiert (%2 Seiten)</translation>
    </message>
</context>
<context>
    <name>lpg::ui::SankeyView</name>
    <message>
        <source>&amp;Variant:</source>
        <translation>&amp;Variante:</translation>
    </message>
    <message>
        <source>Export &amp;Energy Flows…</source>
        <translation>&amp;Energieflüsse exportieren…</translation>
    </message>
    <message>
        <source>Save the energy-flow diagram as a PNG or SVG image</source>
        <translation>Das Energieflussdiagramm als PNG- oder SVG-Bild speichern</translation>
    </message>
    <message>
        <source>Export…</source>
        <comment>energy flows toolbar button; short</comment>
        <translation>Exportieren…</translation>
    </message>
    <message>
        <source>The powertrain variant whose energy flows are shown</source>
        <translation>Die Antriebsstrangvariante, deren Energieflüsse gezeigt werden</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet…</translation>
    </message>
    <message>
        <source>No energy flows: the plan has errors (see the plan check).</source>
        <translation>Keine Energieflüsse: der Plan hat Fehler (siehe Planprüfung).</translation>
    </message>
    <message>
        <source>No energy flows: the plan has no powertrain. Add a &quot;powertrain&quot; object (or a &quot;compare&quot; list of variants) to the plan, e.g. {&quot;supply&quot;: &quot;load_sensing&quot;, &quot;drive&quot;: &quot;diesel&quot;}.</source>
        <translation>Keine Energieflüsse: der Plan hat keinen Antriebsstrang. Dem Plan ein Objekt &quot;powertrain&quot; (oder eine Liste &quot;compare&quot; von Varianten) hinzufügen, z. B. {&quot;supply&quot;: &quot;load_sensing&quot;, &quot;drive&quot;: &quot;diesel&quot;}.</translation>
    </message>
    <message>
        <source>No energy flows: this variant moves no energy.</source>
        <translation>Keine Energieflüsse: diese Variante überträgt keine Energie.</translation>
    </message>
    <message>
        <source>Diesel</source>
        <translation>Diesel</translation>
    </message>
    <message>
        <source>HVO</source>
        <translation>HVO</translation>
    </message>
    <message>
        <source>Hydrogen</source>
        <translation>Wasserstoff</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>Engine</source>
        <translation>Motor</translation>
    </message>
    <message>
        <source>Fuel cell</source>
        <translation>Brennstoffzelle</translation>
    </message>
    <message>
        <source>Inverter</source>
        <translation>Wechselrichter</translation>
    </message>
    <message>
        <source>Shaft</source>
        <translation>Welle</translation>
    </message>
    <message>
        <source>DC bus</source>
        <translation>Zwischenkreis</translation>
    </message>
    <message>
        <source>Pump</source>
        <translation>Pumpe</translation>
    </message>
    <message>
        <source>EH units</source>
        <translation>EH-Einheiten</translation>
    </message>
    <message>
        <source>Traction</source>
        <translation>Fahrantrieb</translation>
    </message>
    <message>
        <source>PTO</source>
        <translation>Zapfwelle</translation>
    </message>
    <message>
        <source>Valves</source>
        <translation>Ventile</translation>
    </message>
    <message>
        <source>Work</source>
        <translation>Arbeit</translation>
    </message>
    <message>
        <source>Auxiliaries</source>
        <translation>Nebenverbraucher</translation>
    </message>
    <message>
        <source>Load (recoverable)</source>
        <translation>Last (rückgewinnbar)</translation>
    </message>
    <message>
        <source>Engine loss</source>
        <translation>Motorverlust</translation>
    </message>
    <message>
        <source>Fuel-cell loss</source>
        <translation>Brennstoffzellenverlust</translation>
    </message>
    <message>
        <source>Battery loss</source>
        <translation>Batterieverlust</translation>
    </message>
    <message>
        <source>E-machine loss</source>
        <translation>E-Maschinen-Verlust</translation>
    </message>
    <message>
        <source>Inverter loss</source>
        <translation>Wechselrichterverlust</translation>
    </message>
    <message>
        <source>Pump loss</source>
        <translation>Pumpenverlust</translation>
    </message>
    <message>
        <source>Throttling loss</source>
        <translation>Drosselverlust</translation>
    </message>
    <message>
        <source>Bypass and bleed loss</source>
        <translation>Umlauf- und Spülverlust</translation>
    </message>
    <message>
        <source>Fill loss</source>
        <translation>Füllverlust</translation>
    </message>
    <message>
        <source>Meter-out loss</source>
        <translation>Ablaufverlust</translation>
    </message>
    <message>
        <source>Actuator friction</source>
        <translation>Aktorreibung</translation>
    </message>
    <message>
        <source>Transmission loss</source>
        <translation>Getriebeverlust</translation>
    </message>
    <message>
        <source>Brakes</source>
        <translation>Bremsen</translation>
    </message>
    <message>
        <source>Curtailed</source>
        <translation>Abgeregelt</translation>
    </message>
    <message>
        <source>Loss: %1</source>
        <translation>Verlust: %1</translation>
    </message>
    <message>
        <source>open centre</source>
        <translation>Open-Center</translation>
    </message>
    <message>
        <source>load sensing</source>
        <translation>Load-Sensing</translation>
    </message>
    <message>
        <source>electro-hydraulic</source>
        <translation>elektrohydraulisch</translation>
    </message>
    <message>
        <source>diesel</source>
        <translation>Diesel</translation>
    </message>
    <message>
        <source>H₂ engine</source>
        <translation>H₂-Motor</translation>
    </message>
    <message>
        <source>diesel-electric</source>
        <translation>dieselelektrisch</translation>
    </message>
    <message>
        <source>battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>grid</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>fuel cell</source>
        <translation>Brennstoffzelle</translation>
    </message>
    <message>
        <source>%1 — %2, %3</source>
        <translation>%1 — %2, %3</translation>
    </message>
    <message>
        <source>Energy flows per cycle: %1</source>
        <translation>Energieflüsse je Arbeitsspiel: %1</translation>
    </message>
    <message>
        <source>Energy carrier %1 per cycle · bands ∝ energy · recovered energy loops back over the top</source>
        <translation>Energieträger %1 je Arbeitsspiel · Bänder ∝ Energie · zurückgewonnene Energie läuft oben herum zurück</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>%1: %2 per cycle (%3 of the carrier)</source>
        <translation>%1: %2 je Arbeitsspiel (%3 des Energieträgers)</translation>
    </message>
    <message>
        <source>%1 → %2: %3 per cycle (%4 of the carrier)</source>
        <translation>%1 → %2: %3 je Arbeitsspiel (%4 des Energieträgers)</translation>
    </message>
    <message>
        <source>There is no energy-flow diagram to export: the plan has no powertrain.</source>
        <translation>Es gibt kein Energieflussdiagramm zum Exportieren: der Plan hat keinen Antriebsstrang.</translation>
    </message>
    <message>
        <source>LPG energy flows — %1</source>
        <translation>LPG-Energieflüsse — %1</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>There is no energy-flow diagram to export.</source>
        <translation>Es gibt kein Energieflussdiagramm zum Exportieren.</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>Export Energy Flows</source>
        <translation>Energieflüsse exportieren</translation>
    </message>
    <message>
        <source>Exported the energy flows to %1</source>
        <translation>Energieflüsse nach %1 exportiert</translation>
    </message>
</context>
<context>
    <name>lpg::ui::StartEdit</name>
    <message>
        <source>append</source>
        <translation>anschließend</translation>
    </message>
    <message>
        <source>simultaneous</source>
        <translation>gleichzeitig</translation>
    </message>
    <message>
        <source>at time</source>
        <translation>zum Zeitpunkt</translation>
    </message>
    <message>
        <source>append: after all earlier tasks; simultaneous: with the previous task; at time: at a fixed time within the cycle</source>
        <translation>anschließend: nach allen früheren Aufgaben; gleichzeitig: mit der vorherigen Aufgabe; zum Zeitpunkt: zu einer festen Zeit im Arbeitsspiel</translation>
    </message>
</context>
<context>
    <name>lpg::ui::SummaryPanel</name>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Actuators</source>
        <translation>Aktoren</translation>
    </message>
    <message>
        <source>Energy Ledger (task × actuator)</source>
        <translation>Energiebilanz (Aufgabe × Aktor)</translation>
    </message>
    <message>
        <source>Summary:</source>
        <translation>Zusammenfassung:</translation>
    </message>
    <message>
        <source>not computed — the plan has errors (see the plan check)</source>
        <translation>nicht berechnet — der Plan enthält Fehler (siehe Planprüfung)</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>wird berechnet…</translation>
    </message>
    <message>
        <source>Cycle time:</source>
        <translation>Spielzeit:</translation>
    </message>
    <message>
        <source>Cycles:</source>
        <translation>Arbeitsspiele:</translation>
    </message>
    <message>
        <source>Plan duration:</source>
        <translation>Plandauer:</translation>
    </message>
    <message>
        <source>Peak total demand:</source>
        <translation>Maximaler Gesamtbedarf:</translation>
    </message>
    <message>
        <source>Mean total demand:</source>
        <translation>Mittlerer Gesamtbedarf:</translation>
    </message>
    <message>
        <source>Energy per cycle:</source>
        <translation>Energie pro Arbeitsspiel:</translation>
    </message>
    <message>
        <source>Energy per operating hour:</source>
        <translation>Energie pro Betriebsstunde:</translation>
    </message>
    <message>
        <source>Energy demand (plan):</source>
        <translation>Energiebedarf (Plan):</translation>
    </message>
    <message>
        <source>Recoverable energy (plan):</source>
        <translation>Rückgewinnbare Energie (Plan):</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <translation>%1 bei %2</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
</context>
<context>
    <name>lpg::ui::TaskParametersPanel</name>
    <message>
        <source>between %1 and %2</source>
        <translation>zwischen %1 und %2</translation>
    </message>
    <message>
        <source>above %1 and at most %2</source>
        <translation>über %1 und höchstens %2</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>über %1</translation>
    </message>
    <message>
        <source>at least %1</source>
        <translation>mindestens %1</translation>
    </message>
    <message>
        <source>at most %1</source>
        <translation>höchstens %1</translation>
    </message>
    <message>
        <source>a finite number</source>
        <translation>eine endliche Zahl</translation>
    </message>
    <message>
        <source>default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <source>The plan has no tasks yet.</source>
        <translation>Der Plan hat noch keine Aufgaben.</translation>
    </message>
    <message>
        <source>Select a task in the plan to see its parameters.</source>
        <translation>Wählen Sie eine Aufgabe im Plan, um ihre Parameter zu sehen.</translation>
    </message>
    <message>
        <source>Task %1 · %2</source>
        <translation>Aufgabe %1 · %2</translation>
    </message>
    <message>
        <source>The machine has no task &quot;%1&quot;; its keys are kept as they are.</source>
        <translation>Die Maschine hat keine Aufgabe „%1“; ihre Schlüssel bleiben unverändert erhalten.</translation>
    </message>
    <message>
        <source>This task has no machine-specific parameters; duration, values, velocity, ramp and load are edited in the plan table.</source>
        <translation>Diese Aufgabe hat keine maschinenspezifischen Parameter; Dauer, Werte, Geschwindigkeit, Rampe und Last werden in der Plantabelle bearbeitet.</translation>
    </message>
    <message>
        <source>(default)</source>
        <translation>(Standard)</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>%1 (not allowed)</source>
        <translation>%1 (nicht zulässig)</translation>
    </message>
    <message>
        <source>Other keys of this task in the plan file, kept as they are: %1</source>
        <translation>Weitere Schlüssel dieser Aufgabe in der Plandatei, unverändert erhalten: %1</translation>
    </message>
    <message>
        <source>Task %1, %2: &quot;%3&quot; is not a number; enter a number %4, or nothing for the default.</source>
        <translation>Aufgabe %1, %2: „%3“ ist keine Zahl; geben Sie eine Zahl %4 ein oder nichts für den Standardwert.</translation>
    </message>
    <message>
        <source>Task %1, %2: %3 is out of range; it must be %4.</source>
        <translation>Aufgabe %1, %2: %3 liegt außerhalb des Bereichs; zulässig ist %4.</translation>
    </message>
    <message>
        <source>Change %1 of task %2</source>
        <translation>%1 von Aufgabe %2 ändern</translation>
    </message>
</context>
<context>
    <name>lpg::ui::TaskSelector</name>
    <message>
        <source>Double-click a machine to use it. Double-click a function, press Enter or drag it into the plan to add a task.</source>
        <translation>Doppelklicken Sie auf eine Maschine, um sie zu verwenden. Doppelklicken Sie auf eine Funktion, drücken Sie die Eingabetaste oder ziehen Sie sie in den Plan, um eine Aufgabe hinzuzufügen.</translation>
    </message>
    <message>
        <source>The preset of %1 is missing.</source>
        <translation>Die Vorlage von %1 fehlt.</translation>
    </message>
    <message>
        <source>Use machine %1</source>
        <translation>Maschine %1 verwenden</translation>
    </message>
    <message>
        <source>This function belongs to the %1: double-click the machine first to use it for the plan.</source>
        <translation>Diese Funktion gehört zur Maschine %1: Doppelklicken Sie zuerst auf die Maschine, um sie für den Plan zu verwenden.</translation>
    </message>
</context>
<context>
    <name>lpg::ui::TaskSelectorModel</name>
    <message>
        <source>Machine and function</source>
        <translation>Maschine und Funktion</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 — preset %2.
Double-click or press Enter to use this machine for the plan.</source>
        <translation>%1 — Vorlage %2.
Doppelklicken oder Eingabetaste drücken, um diese Maschine für den Plan zu verwenden.</translation>
    </message>
    <message>
        <source>%1: its preset %2 was not found in the data directory.</source>
        <translation>%1: Die Vorlage %2 wurde im Datenverzeichnis nicht gefunden.</translation>
    </message>
    <message>
        <source>%1 (%2)
Double-click, press Enter or drag it into the plan to add it after the selected task.</source>
        <translation>%1 (%2)
Doppelklicken, Eingabetaste drücken oder in den Plan ziehen, um sie nach der ausgewählten Aufgabe hinzuzufügen.</translation>
    </message>
</context>
<context>
    <name>lpg::ui::VariantTable</name>
    <message>
        <source>&amp;Copy Variant Rows</source>
        <translation>Varianten&amp;zeilen kopieren</translation>
    </message>
    <message>
        <source>Copy the selected variants (all when none is selected) as spreadsheet rows with a header</source>
        <translation>Die ausgewählten Varianten (alle, wenn keine ausgewählt ist) als Tabellenzeilen mit Kopfzeile kopieren</translation>
    </message>
    <message>
        <source>No powertrain: the plan is computed at the actuators. Add one in the Powertrain panel to compare fuel, battery and hydrogen here.</source>
        <translation>Kein Antriebsstrang: Der Plan wird an den Antrieben berechnet. Fügen Sie im Bereich „Antriebsstrang“ einen hinzu, um hier Kraftstoff, Batterie und Wasserstoff zu vergleichen.</translation>
    </message>
    <message>
        <source>The powertrain was not computed: see the Plan Check.</source>
        <translation>Der Antriebsstrang wurde nicht berechnet: siehe Planprüfung.</translation>
    </message>
    <message numerus="yes">
        <source>%n variant(s) · per hour of work and per shift of %1 (work share %2) · savings against “%3”</source>
        <translation>
            <numerusform>%n Variante · je Arbeitsstunde und je Schicht von %1 (Arbeitsanteil %2) · Einsparungen gegenüber „%3“</numerusform>
            <numerusform>%n Varianten · je Arbeitsstunde und je Schicht von %1 (Arbeitsanteil %2) · Einsparungen gegenüber „%3“</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing to copy: no powertrain variants were computed.</source>
        <translation>Nichts zu kopieren: Es wurden keine Antriebsstrang-Varianten berechnet.</translation>
    </message>
    <message numerus="yes">
        <source>Copied %n variant row(s) as tab-separated text</source>
        <translation>
            <numerusform>%n Variantenzeile als tabulatorgetrennten Text kopiert</numerusform>
            <numerusform>%n Variantenzeilen als tabulatorgetrennten Text kopiert</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>lpg::ui::VariantTableModel</name>
    <message>
        <source>The first variant is the reference of the savings.</source>
        <translation>Die erste Variante ist die Referenz der Einsparungen.</translation>
    </message>
    <message>
        <source>Does not apply to this powertrain</source>
        <translation>Gilt nicht für diesen Antriebsstrang</translation>
    </message>
    <message>
        <source>Per hour of work (the plan&apos;s cycles repeated)</source>
        <translation>Je Arbeitsstunde (die Zyklen des Plans wiederholt)</translation>
    </message>
    <message>
        <source>Per shift: the cycles for the shift&apos;s work share, idling for the rest</source>
        <translation>Je Schicht: die Zyklen für den Arbeitsanteil der Schicht, im Rest Leerlauf</translation>
    </message>
    <message>
        <source>Battery a shift needs at the beginning of life (BoL): the shift&apos;s energy over the usable depth of discharge</source>
        <translation>Batterie, die eine Schicht zu Lebensbeginn (BoL) braucht: die Energie der Schicht durch die nutzbare Entladetiefe</translation>
    </message>
    <message>
        <source>Battery a shift needs at the end of life (EoL): at 80 % state of health</source>
        <translation>Batterie, die eine Schicht am Lebensende (EoL) braucht: bei 80 % Alterungszustand</translation>
    </message>
    <message>
        <source>Of the battery installed</source>
        <translation>Der eingebauten Batterie</translation>
    </message>
    <message>
        <source>Highest battery current over the run, in multiples of its capacity</source>
        <translation>Höchster Batteriestrom im Lauf, als Vielfaches ihrer Kapazität</translation>
    </message>
    <message>
        <source>Lowest state of charge over the shift</source>
        <translation>Niedrigster Ladezustand über die Schicht</translation>
    </message>
    <message>
        <source>Hydrogen tank for one shift (350 bar)</source>
        <translation>Wasserstofftank für eine Schicht (350 bar)</translation>
    </message>
    <message>
        <source>Less energy drawn from the carrier than the first variant</source>
        <translation>Weniger Energie aus dem Energieträger als die erste Variante</translation>
    </message>
    <message>
        <source>Less fuel than the first variant</source>
        <translation>Weniger Kraftstoff als die erste Variante</translation>
    </message>
    <message>
        <source>Variant</source>
        <translation>Variante</translation>
    </message>
    <message>
        <source>Supply</source>
        <translation>Versorgung</translation>
    </message>
    <message>
        <source>Drive</source>
        <translation>Antrieb</translation>
    </message>
    <message>
        <source>Fuel</source>
        <translation>Kraftstoff</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>Batterie</translation>
    </message>
    <message>
        <source>Grid</source>
        <translation>Netz</translation>
    </message>
    <message>
        <source>H₂</source>
        <translation>H₂</translation>
    </message>
    <message>
        <source>CO₂
fossil</source>
        <translation>CO₂
fossil</translation>
    </message>
    <message>
        <source>Mean
power</source>
        <translation>Mittlere
Leistung</translation>
    </message>
    <message>
        <source>Fuel per
shift</source>
        <translation>Kraftstoff
je Schicht</translation>
    </message>
    <message>
        <source>Battery
BoL</source>
        <translation>Batterie
BoL</translation>
    </message>
    <message>
        <source>Battery
EoL</source>
        <translation>Batterie
EoL</translation>
    </message>
    <message>
        <source>Battery
mass</source>
        <translation>Batterie-
masse</translation>
    </message>
    <message>
        <source>Battery
volume</source>
        <translation>Batterie-
volumen</translation>
    </message>
    <message>
        <source>Peak
C-rate</source>
        <translation>Spitzen-
C-Rate</translation>
    </message>
    <message>
        <source>Min. state
of charge</source>
        <translation>Min. Lade-
zustand</translation>
    </message>
    <message>
        <source>H₂ per
shift</source>
        <translation>H₂ je
Schicht</translation>
    </message>
    <message>
        <source>H₂ tank
mass</source>
        <translation>H₂-Tank
Masse</translation>
    </message>
    <message>
        <source>H₂ tank
volume</source>
        <translation>H₂-Tank
Volumen</translation>
    </message>
    <message>
        <source>Energy
saving</source>
        <translation>Energie-
einsparung</translation>
    </message>
    <message>
        <source>Fuel
saving</source>
        <translation>Kraftstoff-
einsparung</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>LPG — Load Profile Generator for non-road mobile machinery.</source>
        <translation>LPG — Lastprofil-Generator für mobile Arbeitsmaschinen.</translation>
    </message>
    <message>
        <source>Machine Presets</source>
        <translation>Maschinenvorlagen</translation>
    </message>
    <message>
        <source>Some machine presets could not be read:

%1</source>
        <translation>Einige Maschinenvorlagen konnten nicht gelesen werden:

%1</translation>
    </message>
    <message>
        <source>Open Plan</source>
        <translation>Plan öffnen</translation>
    </message>
    <message>
        <source>User-interface language: en or de (default: the setting in Help → Language, else the system&apos;s).</source>
        <translation>Sprache der Benutzeroberfläche: en oder de (Vorgabe: die Einstellung unter Hilfe → Sprache, sonst die des Systems).</translation>
    </message>
    <message>
        <source>The %1 translation was not found in %2; LPG runs in English.</source>
        <translation>Die Übersetzung %1 wurde in %2 nicht gefunden; LPG läuft auf Englisch.</translation>
    </message>
    <message>
        <source>Plan to open: a *.lpg.json file or the id of a bundled example (default: %1).</source>
        <translation>Zu öffnender Plan: eine *.lpg.json-Datei oder die ID eines mitgelieferten Beispiels (Standard: %1).</translation>
    </message>
</context>
</TS>
