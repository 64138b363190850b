# expect: sensors.total_station.station: no station 'TS9'
name: bad
world: building_parking
duration: 5
start: {x: 2.0, y: 10.0}
route: {waypoints: [[3.0, 10.0]], closed: false}
sensors:
  total_station: {station: "TS_L0, TS9"}
