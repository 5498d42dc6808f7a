target_sources(blast_sim PRIVATE compare_params.cpp compare_parser.cpp compare_analysis.cpp
                                 compare_reference.cpp)
