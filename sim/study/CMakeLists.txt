target_sources(blast_sim PRIVATE study_params.cpp study_parser.cpp study_points.cpp accuracy.cpp
                                 study_analysis.cpp)
