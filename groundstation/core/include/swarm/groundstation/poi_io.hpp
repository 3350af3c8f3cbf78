// Readers of mission POI files. Every error names the file, the line and the
// field: a close before an open, a negative prize or service time, a
// duplicate or invalid id, a non-finite or malformed number, a POI (or home)
// outside the mission area. They throw ConfigError; nothing is repaired.
//
// CSV (comma-separated; '#' starts a comment line; names cannot hold commas).
// Optional settings rows come first, then the header row, then one row per POI:
//   home,X,Y,Z                                 (required) [m]
//   start_time,T                               (default 0) [s]
//   area,XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX         (optional) [m]
//   id,name,x,y,z,prize,window_open,window_close,service[,sensors]
//   1,bridge,10,5,3,10,0,120,5
//   2,plant,20,5,3,8,0,200,5,thermal;gas
// The optional last column lists the sensors the POI needs, ';'-separated.
//
// YAML:
//   home: [0, 0, 2]                # required [m]
//   start_time_s: 0                # default 0 [s]
//   area: {min: [x, y, z], max: [x, y, z]}   # optional [m]
//   pois:
//     - {id: 1, name: bridge, position: [10, 5, 3], prize: 10,
//        window_open_s: 0, window_close_s: 120, service_s: 5,
//        sensors: "thermal;gas"}      # optional, ';'-separated
#pragma once

#include <string>

#include "swarm/groundstation/poi.hpp"

namespace swarm::groundstation {

MissionInput read_poi_csv(const std::string& path);
MissionInput parse_poi_csv(const std::string& text, const std::string& origin);
MissionInput read_poi_yaml(const std::string& path);
MissionInput parse_poi_yaml(const std::string& text, const std::string& origin);

}  // namespace swarm::groundstation
