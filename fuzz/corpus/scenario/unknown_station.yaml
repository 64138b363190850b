# expect: sensors.total_station.station: no station 'TS9'
name: bad
world: living_room
duration: 5
start: {x: 1.0, y: 1.2}
route: {waypoints: [[2.0, 1.2]], closed: false}
sensors:
  total_station: {station: TS9}
