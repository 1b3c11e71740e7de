# reference/model: see reference/CMakeLists.txt
