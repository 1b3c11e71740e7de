# reference/render: see reference/CMakeLists.txt
