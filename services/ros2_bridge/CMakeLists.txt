# placeholder: replaced by the owner of services/ros2_bridge
