#pragma once

#include "harness/recording/SensorRecorder.h"
#include "slam_core/geometry/Pose2.h"
#include "slam_core/messages/ImuSample.h"
#include "slam_core/messages/LidarScan.h"
#include "slam_core/messages/PointCloud.h"
#include "slam_core/messages/RgbdFrame.h"
#include "slam_core/messages/TotalStationObservation.h"
#include "slam_core/messages/WheelEncoderSample.h"

namespace slamsim::harness {

// The recorded formats of the shipped sensors, as docs/RECORDING.md documents them, each
// written through the sensor-agnostic SensorRecorder.

// A completed 2D scan, the laser's mount and the true base pose at the scan's stamp into
// log.clf; its beam times into laser_beam_times.csv.
void recordLaser(SensorRecorder& recorder, const core::LidarScan& scan,
                 const core::Pose2& laser_in_base, const core::Pose2& truth);
// imu.csv.
void recordImu(SensorRecorder& recorder, const core::ImuSample& sample);
// encoders.csv.
void recordEncoders(SensorRecorder& recorder, const core::WheelEncoderSample& sample);
// total_station.csv.
void recordTotalStation(SensorRecorder& recorder, const core::TotalStationObservation& o);
// lidar3d/NNNNNN.pcd, indexed in lidar3d.csv.
void recordLidar3d(SensorRecorder& recorder, const core::PointCloud& cloud);
// depth/ and (with colour) rgb/NNNNNN.png, indexed with the intrinsics in rgbd.csv.
void recordRgbd(SensorRecorder& recorder, const core::RgbdFrame& frame);

}  // namespace slamsim::harness
