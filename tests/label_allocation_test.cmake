# Loaded by CTest after test discovery: labels the allocation-counting test.
set_tests_properties(NativePlannerAllocations.NoneAnIterationOnceWarm PROPERTIES LABELS no_sanitizer)
