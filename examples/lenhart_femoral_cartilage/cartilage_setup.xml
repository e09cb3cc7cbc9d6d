<?xml version="1.0" encoding="UTF-8"?>
<!-- Lenhart et al. 2015's femoral cartilage, which is not public, grown on the femur's subchondral bone (which is):
     kneesim run examples/lenhart_femoral_cartilage/cartilage_setup.xml
     writes results/lenhart2015-R-femur-cartilage.{stl,vtp}, its per-vertex thickness, and results/lenhart2015.osim,
     the model with its femur_cartilage on the new mesh (every other input file re-pointed to ../shared/data). -->
<CartilageFromBoneTool name="lenhart2015-R-femur-cartilage">
  <bone_mesh_file>../../../shared/data/lenhart2015/Geometry/lenhart2015-R-femur-subchondral-bone.stl</bone_mesh_file>
  <!-- 3 mm: the thickness lenhart2015.osim gives each of its cartilage meshes -->
  <thickness>0.003</thickness>
  <!-- The rim half as thick, over 5 mm: measured on the model's tibial cartilage over its subchondral bone
       (components/geometry/CartilageFromBone.h) -->
  <rim_fraction>0.5</rim_fraction>
  <taper_width>0.005</taper_width>
  <model_file>../../../shared/data/lenhart2015/lenhart2015.osim</model_file>
  <contact_mesh>femur_cartilage</contact_mesh>
  <results_directory>results</results_directory>
</CartilageFromBoneTool>
