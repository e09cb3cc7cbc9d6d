<?xml version="1.0" encoding="UTF-8"?>
<!-- From MR images to a knee model (issue 18 point 5) on the phantom of a real right knee: pymskt's manual label map
     made into a DESS-like image at SNR 40 (bench/phantoms/phantom_bench.cpp writes it; generated, not committed), with
     the key-slice points the bench derives from the labels (points.csv, committed: femoral and tibial, every 5th slice).
     Run from the repository root:
       build/bin/phantom_bench --out build/phantoms
       build/bin/kneesim mr-model examples/mr_to_model/segment_setup.xml examples/mr_to_model/results
     README.md says what is written and what the registration assumes. -->
<OpenSimDocument Version="40000">
  <SegmentationTool name="phantom_knee">
    <image_file>../../build/phantoms/phantom_snr40.nrrd</image_file>
    <points_file>points.csv</points_file>
    <knee_side>right</knee_side>
    <!-- 10,000 triangles per closed surface (the thesis' 40,000 is the default): the articular half of each, ~5,000
         triangles, keeps the passive flexion's contact to seconds per frame. -->
    <target_triangles>10000</target_triangles>
  </SegmentationTool>
</OpenSimDocument>
