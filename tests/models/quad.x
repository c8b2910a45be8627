xof 0303txt 0032

# A textured quad, written the DirectX way: left-handed coordinates, clockwise front faces,
# UVs with v = 0 at the top of the image. Its front faces -Z, towards a DirectX camera.
Frame Root {
  FrameTransformMatrix {
    1.0, 0.0, 0.0, 0.0,
    0.0, 1.0, 0.0, 0.0,
    0.0, 0.0, 1.0, 0.0,
    0.0, 0.0, 0.0, 1.0;;
  }
  Mesh Quad {
    4;
    -1.0; -1.0; 0.0;,
     1.0; -1.0; 0.0;,
     1.0;  1.0; 0.0;,
    -1.0;  1.0; 0.0;;
    2;
    3; 0, 2, 1;,
    3; 0, 3, 2;;
    MeshNormals {
      1;
      0.0; 0.0; -1.0;;
      2;
      3; 0, 0, 0;,
      3; 0, 0, 0;;
    }
    MeshTextureCoords {
      4;
      0.0; 1.0;,
      1.0; 1.0;,
      1.0; 0.0;,
      0.0; 0.0;;
    }
    MeshMaterialList {
      1;
      2;
      0,
      0;;
      Material rgby {
        0.8; 0.6; 0.4; 1.0;;
        10.0;
        0.0; 0.0; 0.0;;
        0.0; 0.0; 0.0;;
        TextureFilename {
          "rgby.png";
        }
      }
    }
  }
}
