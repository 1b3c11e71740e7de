# reference/formulas: see reference/CMakeLists.txt
