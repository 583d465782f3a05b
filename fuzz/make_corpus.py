#!/usr/bin/env python3
"""Writes the seed corpora in fuzz/corpus/<target>/: small valid files of every layout each target reads.

The first byte of a metaimage, nrrd or nifti seed picks the layout (see the target's source); two-file layouts
put the data file after the separator SPLIT. Run from anywhere: python3 fuzz/make_corpus.py
"""
import gzip
import io
import math
import os
import struct
import zipfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
SPLIT = b"\n--FP-DATA--\n"


def write(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def ramp(n, scale=1):
    return bytes((i * scale) % 256 for i in range(n))


def floats(values, fmt="<f"):
    return b"".join(struct.pack(fmt, v) for v in values)


def metaimage():
    base = (b"ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 0.5 0.5 1\n"
            b"ElementType = MET_UCHAR\n")
    write("metaimage", "mha-uchar", b"\x00" + base + b"ElementDataFile = LOCAL\n" + ramp(24, 10))
    samples = floats([float(i) for i in range(22)] + [math.nan, math.inf])
    packed = zlib.compress(samples)
    write("metaimage", "mha-float-zlib",
          b"\x00ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
          b"CompressedData = True\nCompressedDataSize = " + str(len(packed)).encode() +
          b"\nTransformMatrix = 0 1 0 1 0 0 0 0 1\nOffset = -1 2.5 3\nElementSpacing = 0.3 0.3 -0.6\n"
          b"DimSize = 4 3 2\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n" + packed)
    write("metaimage", "mha-short-msb-4d",
          b"\x00NDims = 4\nDimSize = 2 2 2 1\nElementSpacing = 1 1 1 1\nElementType = MET_SHORT\n"
          b"ElementByteOrderMSB = True\nHeaderSize = -1\nElementNumberOfChannels = 1\nElementDataFile = LOCAL\n" +
          b"".join(struct.pack(">h", v) for v in (-300, -1, 0, 1, 2, 100, 3000, 32767)))
    write("metaimage", "mhd-raw", b"\x01" + base + b"ElementDataFile = data.raw\n" + SPLIT + ramp(24, 7))
    packed = zlib.compress(ramp(24, 11))
    write("metaimage", "mhd-zlib-at-end",
          b"\x01" + base + b"CompressedData = True\nCompressedDataSize = " + str(len(packed)).encode() +
          b"\nHeaderSize = -1\nElementDataFile = data.raw\n" + SPLIT + b"junk" + packed)


def nrrd():
    base = b"NRRD0004\n# seed\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nspacings: 0.5 0.5 1\n"
    write("nrrd", "nrrd-uchar", b"\x00" + base + b"encoding: raw\n\n" + ramp(24, 10))
    samples = floats([float(i) - 5 for i in range(22)] + [math.nan, -math.inf])
    write("nrrd", "nrrd-float-gzip",
          b"\x00NRRD0005\ntype: float\ndimension: 3\nsizes: 4 3 2\nendian: little\nencoding: gzip\n"
          b"space: left-posterior-superior\nspace directions: (0.5,0,0) (0,0.5,0) (0,0,-1)\n"
          b"space origin: (1,2,3)\nkinds: domain domain domain\nkey:=value\n\n" + gzip.compress(samples))
    write("nrrd", "nrrd-ushort-big-4d",
          b"\x00NRRD0004\ntype: unsigned short\ndimension: 4\nsizes: 1 2 2 2\nkinds: scalar domain domain domain\n"
          b"space dimension: 3\nspace directions: none (1,0,0) (0,1,0) (0,0,1)\nendian: big\nencoding: raw\n"
          b"byte skip: -1\n\n" + b"".join(struct.pack(">H", v) for v in range(0, 8000, 1000)))
    write("nrrd", "nhdr-raw-skips",
          b"\x01" + base + b"encoding: raw\ndata file: data.raw\nline skip: 1\nbyte skip: 2\n" + SPLIT +
          b"a text line\nxx" + ramp(24, 9))
    write("nrrd", "nhdr-gzip",
          b"\x01" + base + b"encoding: gzip\ndatafile: data.raw\n" + SPLIT + gzip.compress(ramp(24, 5)))
    write("nrrd", "magic-nrrd", b"\x02" + base + b"encoding: raw\n\n" + ramp(24, 3))


def nifti_header(dims, datatype, bitpix, vox_offset, magic=b"n+1\0", endian="<", pixdim=(1, 0.5, 0.5, 1),
                 slope=0.0, intercept=0.0, qform=0, sform=0):
    h = bytearray(348)
    struct.pack_into(endian + "i", h, 0, 348)
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into(endian + "8h", h, 40, *dim)
    struct.pack_into(endian + "hh", h, 70, datatype, bitpix)
    struct.pack_into(endian + "8f", h, 76, *(list(pixdim) + [0] * (8 - len(pixdim))))
    struct.pack_into(endian + "fff", h, 108, vox_offset, slope, intercept)
    struct.pack_into(endian + "hh", h, 252, qform, sform)
    if qform:
        struct.pack_into(endian + "6f", h, 256, 0.0, 0.0, 1.0, -10.0, 5.0, 2.0)
    if sform:
        struct.pack_into(endian + "12f", h, 280, 0.5, 0, 0, -1, 0, 0.5, 0, 2, 0, 0, -1, 3)
    h[344:348] = magic
    return bytes(h)


def nifti():
    single = nifti_header((4, 3, 2), 2, 8, 352.0) + b"\0\0\0\0" + ramp(24, 10)
    write("nifti", "nii-uchar", b"\x00" + single)
    big = nifti_header((2, 2, 2), 4, 16, 352.0, endian=">", slope=2.0, intercept=-5.0, qform=1, pixdim=(-1, 1, 1, 2))
    write("nifti", "nii-int16-big-qform",
          b"\x00" + big + b"\0\0\0\0" + b"".join(struct.pack(">h", v) for v in (-9, 0, 1, 2, 3, 400, 5, 6)))
    sform = nifti_header((2, 2, 2, 1), 16, 32, 352.0, sform=1)
    sform_data = floats([0.0, 1.5, math.nan, 3.0, math.inf, -2.0, 7.0, 1.0])
    write("nifti", "nii-float-sform", b"\x00" + sform + b"\0\0\0\0" + sform_data)
    write("nifti", "niigz-harness-gzips", b"\x01" + single)
    write("nifti", "niigz-as-given", b"\x02" + gzip.compress(sform + b"\0\0\0\0" + sform_data))
    pair = nifti_header((4, 3, 2), 512, 16, 0.0, magic=b"ni1\0")
    write("nifti", "hdr-img-uint16",
          b"\x03" + pair + SPLIT + b"".join(struct.pack("<H", 1000 * i) for i in range(24)))


def kretz_item(group, element, payload):
    return struct.pack("<HHI", group, element, len(payload)) + payload


def kretz():
    magic = b"KRETZFILE 1.0   "
    ni, nj, nk = 8, 5, 4
    items = [kretz_item(0xC000, 1, struct.pack("<H", ni)), kretz_item(0xC000, 2, struct.pack("<H", nj)),
             kretz_item(0xC000, 3, struct.pack("<H", nk)),
             kretz_item(0xC100, 1, struct.pack("<d", 0.0005)),  # 0.5 mm radial step
             kretz_item(0xC200, 1, struct.pack("<d", 20.0)),  # first radius 10 mm
             kretz_item(0xC200, 2, struct.pack("<d", -10.0)),  # rotation axis 5 mm
             kretz_item(0xC300, 1, floats([math.pi / 2 - 0.3 + 0.2 * k for k in range(nk)], "<d")),
             kretz_item(0xC300, 2, floats([math.pi / 2 - 0.3 + 0.15 * j for j in range(nj)], "<d")),
             kretz_item(0x0110, 0x0002, b"ignored item"),
             kretz_item(0xD000, 1, ramp(ni * nj * nk, 13))]
    write("kretz", "vol-toroidal", magic + b"".join(items))
    cartesian = [kretz_item(0xC000, 1, struct.pack("<H", 4)), kretz_item(0xC000, 2, struct.pack("<H", 3)),
                 kretz_item(0xC000, 3, struct.pack("<H", 2)), kretz_item(0x0010, 0x0022, struct.pack("<d", 0.0006)),
                 kretz_item(0xD000, 1, ramp(24, 10))]
    write("kretz", "vol-cartesian", magic + b"".join(cartesian))
    # Voluson 4D: D000,0001 holds frame 0, D600,0001 all three frames one after another.
    frames = [ramp(24, 10 + 3 * f) for f in range(3)]
    four_d = cartesian[:4] + [kretz_item(0xD000, 1, frames[0]), kretz_item(0xD600, 1, b"".join(frames))]
    write("kretz", "vol-4d-cartesian", magic + b"".join(four_d))
    return magic + b"".join(four_d)


def zip_archives(four_d_vol, dicom_files):
    def archive(members, method=zipfile.ZIP_DEFLATED):
        out = io.BytesIO()
        with zipfile.ZipFile(out, "w", method) as z:
            for name, data in members:
                info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))  # fixed: the corpus is reproducible
                info.compress_type = method
                z.writestr(info, data)
        return out.getvalue()
    write("zip", "4dv-deflated", archive([("readme.txt", b"exported"), ("scan.vol", four_d_vol)]))
    write("zip", "3dv-stored", archive([("scan.vol", four_d_vol)], zipfile.ZIP_STORED))
    write("zip", "dicom-inside", archive([("IM0001", b"\0" * 128 + b"DICM" + b"\0" * 16)]))
    # Real DICOM inside: one enhanced file; a folder of two classic slices of one series with a text file.
    write("zip", "dicom-enhanced", archive([("DICOM/IM0001", dicom_files["enhanced"])]))
    write("zip", "dicom-series", archive([("exam/readme.txt", b"exported")] +
                                         [("exam/S1/IM%d.dcm" % k, f) for k, f in enumerate(dicom_files["slices"])]))
    write("zip", "dicom-voluson", archive([("DICOM/IM0001", dicom_files["voluson"])]))


def stl_file(triangles):
    out = b"FetalPrint seed".ljust(80, b" ") + struct.pack("<I", len(triangles))
    for t in triangles:
        out += floats([0, 0, 0]) + b"".join(floats(v) for v in t) + b"\0\0"
    return out


def stl():
    a, b, c, d = (0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)
    write("stl", "tetrahedron", stl_file([(a, c, b), (a, b, d), (a, d, c), (b, c, d)]))
    corners = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    faces = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    cube = []
    for p, q, r, s in faces:
        cube += [(corners[p], corners[q], corners[r]), (corners[p], corners[r], corners[s])]
    write("stl", "cube", stl_file(cube))
    write("stl", "open-triangle", stl_file([(a, b, c)]))
    write("stl", "empty", stl_file([]))


def dicom_element(group, element, vr, value):
    """One explicit VR little endian element; value padded to even length."""
    if len(value) % 2:
        value += b"\0" if vr in (b"UI", b"OB") else b" "
    if vr in (b"OB", b"OW", b"OF", b"OD", b"SQ", b"UN", b"UT"):
        return struct.pack("<HH", group, element) + vr + b"\0\0" + struct.pack("<I", len(value)) + value
    return struct.pack("<HH", group, element) + vr + struct.pack("<H", len(value)) + value


def dicom_sequence(group, element, items):
    """A defined-length sequence of defined-length items, each a bytes object of elements."""
    body = b"".join(struct.pack("<HHI", 0xFFFE, 0xE000, len(item)) + item for item in items)
    return dicom_element(group, element, b"SQ", body)


def dicom_file(elements, transfer_syntax=b"1.2.840.10008.1.2.1"):
    meta = dicom_element(0x0002, 0x0010, b"UI", transfer_syntax)
    group_length = dicom_element(0x0002, 0x0000, b"UL", struct.pack("<I", len(meta)))
    return b"\0" * 128 + b"DICM" + group_length + meta + b"".join(elements)


def dicom():
    rows, cols, frames = 3, 4, 2
    image = [dicom_element(0x0028, 0x0002, b"US", struct.pack("<H", 1)),
             dicom_element(0x0028, 0x0004, b"CS", b"MONOCHROME2"),
             dicom_element(0x0028, 0x0008, b"IS", str(frames).encode()),
             dicom_element(0x0028, 0x0010, b"US", struct.pack("<H", rows)),
             dicom_element(0x0028, 0x0011, b"US", struct.pack("<H", cols)),
             dicom_element(0x0028, 0x0100, b"US", struct.pack("<H", 16)),
             dicom_element(0x0028, 0x0101, b"US", struct.pack("<H", 12)),
             dicom_element(0x0028, 0x0103, b"US", struct.pack("<H", 0))]
    shared = dicom_sequence(0x5200, 0x9229, [
        dicom_sequence(0x0020, 0x9116, [dicom_element(0x0020, 0x0037, b"DS", b"1\\0\\0\\0\\1\\0")]) +
        dicom_sequence(0x0028, 0x9110, [dicom_element(0x0028, 0x0030, b"DS", b"0.5\\0.5")]) +
        dicom_sequence(0x0028, 0x9145, [dicom_element(0x0028, 0x1052, b"DS", b"-10") +
                                        dicom_element(0x0028, 0x1053, b"DS", b"2")])])
    per_frame = dicom_sequence(0x5200, 0x9230, [
        dicom_sequence(0x0020, 0x9113, [dicom_element(0x0020, 0x0032, b"DS", b"0\\0\\%d" % (2 * f))]) +
        dicom_sequence(0x0020, 0x9111, [dicom_element(0x0020, 0x9056, b"SH", b"1")]) for f in range(frames)])
    head = [dicom_element(0x0008, 0x0016, b"UI", b"1.2.840.10008.5.1.4.1.1.4.1"),
            dicom_element(0x0008, 0x0060, b"CS", b"MR")]
    pixels = dicom_element(0x7FE0, 0x0010, b"OW", ramp(rows * cols * frames * 2, 5))
    # Elements in tag order: 0008, 0028, 5200, 7FE0.
    write("dicom", "enhanced-mr", dicom_file(head + image[:2] + image[2:] + [shared, per_frame, pixels]))
    # Float Pixel Data (7FE0,0008) with a NaN, MONOCHROME1; BitsAllocated 32, no BitsStored.
    float_image = [image[0], dicom_element(0x0028, 0x0004, b"CS", b"MONOCHROME1"), image[2], image[3], image[4],
                   dicom_element(0x0028, 0x0100, b"US", struct.pack("<H", 32))]
    float_pixels = dicom_element(0x7FE0, 0x0008, b"OF", floats([0.5 * i for i in range(rows * cols * frames - 1)] +
                                                               [math.nan]))
    write("dicom", "enhanced-float", dicom_file(head + float_image + [shared, per_frame, float_pixels]))
    # The per-frame PlanePositionSequence as VR UN holding its item in implicit VR (as anonymisers leave it): the
    # reader parses those bytes as a sequence itself (dicom_sequence.cpp).
    def implicit_element(group, element, value):
        return struct.pack("<HHI", group, element, len(value)) + value

    def un_sequence(group, element, items):
        body = b"".join(struct.pack("<HHI", 0xFFFE, 0xE000, len(item)) + item for item in items)
        return dicom_element(group, element, b"UN", body)

    per_frame_un = dicom_sequence(0x5200, 0x9230, [
        un_sequence(0x0020, 0x9113, [implicit_element(0x0020, 0x0032, b"0\\0\\%d " % (2 * f))]) +
        dicom_sequence(0x0020, 0x9111, [dicom_element(0x0020, 0x9056, b"SH", b"1")]) for f in range(frames)])
    write("dicom", "enhanced-un-groups", dicom_file(head + image + [shared, per_frame_un, pixels]))
    magic = b"KRETZFILE 1.0   "
    cartesian = [kretz_item(0xC000, 1, struct.pack("<H", 4)), kretz_item(0xC000, 2, struct.pack("<H", 3)),
                 kretz_item(0xC000, 3, struct.pack("<H", 2)), kretz_item(0x0010, 0x0022, struct.pack("<d", 0.0006)),
                 kretz_item(0xD000, 1, ramp(24, 10))]
    us = [dicom_element(0x0008, 0x0016, b"UI", b"1.2.840.10008.5.1.4.1.1.6.1"),
          dicom_element(0x0008, 0x0060, b"CS", b"US")]
    voluson = dicom_file(us + [dicom_element(0x7FE1, 0x0011, b"LO", b"KRETZ_US"),
                               dicom_element(0x7FE1, 0x1101, b"OB", magic + b"".join(cartesian))])
    write("dicom", "voluson-kretz", voluson)
    write("dicom", "us-2d", dicom_file(us + image[:2] + image[3:] +
                                       [dicom_element(0x7FE0, 0x0010, b"OW", ramp(rows * cols * 2, 3))]))
    ct = [dicom_element(0x0008, 0x0016, b"UI", b"1.2.840.10008.5.1.4.1.1.2"),
          dicom_element(0x0008, 0x0060, b"CS", b"CT"), dicom_element(0x0020, 0x000E, b"UI", b"1.2.3.4")]
    slices = []
    for k in range(2):
        geometry = [dicom_element(0x0020, 0x0032, b"DS", b"0\\0\\%d" % k),
                    dicom_element(0x0020, 0x0037, b"DS", b"1\\0\\0\\0\\1\\0")]
        pixel = [dicom_element(0x0028, 0x0030, b"DS", b"0.5\\0.5")]
        slices.append(dicom_file(ct + geometry + image[:2] + image[3:5] + pixel + image[5:] +
                                 [dicom_element(0x7FE0, 0x0010, b"OW", ramp(rows * cols * 2, 7 + k))]))
    return {"enhanced": dicom_file(head + image + [shared, per_frame, pixels]), "slices": slices, "voluson": voluson}


if __name__ == "__main__":
    metaimage()
    nrrd()
    nifti()
    four_d = kretz()
    zip_archives(four_d, dicom())
    stl()
