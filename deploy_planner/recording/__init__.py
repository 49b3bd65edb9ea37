"""Recording: MCAP bags in the rosbag2 layout (profile ros2, ros2msg schemas, CDR
std_msgs/String messages, rosbag2 QoS and metadata), written without rosbag2.

Public surface::

    BagWriter(path).add_topic(name, qos) / .write(topic, json_text, stamp_ns) / .close()
    BagReader(path)  -> iterates BagMessage(topic, text, stamp_ns, qos)
    read_truncated(path), scan(path), recover(src, dst)   for files whose writer died
    bag_path(manifest_id)  -> bags/<UTC stamp>_<manifest id>.mcap
    export_rosbag2_dir(mcap, dir)  -> rosbag2 bag directory (for the rosbags library)
"""
from .naming import bag_path
from .reader import BagError, BagMessage, BagReader, ScanResult, read_truncated, recover, scan
from .rosbag2_dir import export_rosbag2_dir
from .writer import CHUNK_SIZE, FLUSH_INTERVAL_S, BagWriter

__all__ = ["BagError", "BagMessage", "BagReader", "BagWriter", "CHUNK_SIZE", "FLUSH_INTERVAL_S",
           "ScanResult", "bag_path", "export_rosbag2_dir", "read_truncated", "recover", "scan"]
