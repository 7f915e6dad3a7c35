#!/usr/bin/env python3
# Prints the annotated hexdump of spec/FORMAT.md section 10 from the golden stream.
# Usage (from the repository root): tools/format_worked_example.py [STREAM.swv]
import sys
import struct, zlib
b=open(sys.argv[1] if len(sys.argv) > 1 else 'tests/codec/decoder/golden/ico_loop_j3.swv', 'rb').read()
def hx(bs): return ' '.join('%02x'%x for x in bs)
out=[]
out.append("Stream `tests/codec/decoder/golden/ico_loop_j3.swv` (%d bytes): icosahedron base (12 vertices, 20 faces), Loop, J = 3, no update, normal and tangential step 1/2048 of the bbox diagonal. Decoded level 3: 642 vertices, 1280 triangles. Every byte is accounted for below (long runs of Draco and zstd bytes are elided with `..`; the complete file is in the repository; `semiwave info` prints the same structure)." % len(b))
out.append("")
out.append("```")
out.append("offset  bytes                                            meaning")
def row(off, n, meaning, elide=False):
    bs=b[off:off+n]
    s=hx(bs[:8])+' .. '+hx(bs[-4:]) if (elide and n>16) else hx(bs)
    out.append("%06x  %-48s %s"%(off,s,meaning))
row(0,4,'magic "SWV\\x1A"'); row(4,1,'major 1'); row(5,1,'minor 0'); row(6,2,'reserved 0')
pos=8; idx=0
while pos < len(b):
    t=b[pos:pos+4]; L=struct.unpack('<I',b[pos+4:pos+8])[0]
    row(pos,4,'chunk #%d type %s'%(idx,t.decode())); row(pos+4,4,'length %d'%L)
    p=pos+8
    if t==b'HEAD':
        flags,tr,lv,cc,up,v0,f0=struct.unpack('<IBBBBII',b[p:p+16])
        row(p,4,'flags 0'); row(p+4,1,'transform %d (Loop)'%tr); row(p+5,1,'levels J = %d'%lv)
        row(p+6,1,'coefficient_coding %d'%cc); row(p+7,1,'update %d (none)'%up)
        row(p+8,4,'base_vertex_count %d'%v0); row(p+12,4,'base_face_count %d'%f0)
        for i,nm in enumerate(['bbox_min.x','bbox_min.y','bbox_min.z','bbox_max.x','bbox_max.y','bbox_max.z']):
            v=struct.unpack('<d',b[p+16+8*i:p+24+8*i])[0]; row(p+16+8*i,8,'%s %.17g'%(nm,v))
        for j in range(lv):
            for k,nm in enumerate(['normal','tangent']):
                o=p+64+16*j+8*k; v=struct.unpack('<d',b[o:o+8])[0]
                row(o,8,'level %d %s step %.17g'%(j+1,nm,v))
    elif t==b'BASE':
        row(p,5,'Draco magic "DRACO"'); row(p+5,2,'Draco bitstream version 2.2')
        row(p+7,1,'Draco geometry type 1 (triangular mesh)'); row(p+8,1,'Draco method 1 (edgebreaker)')
        row(p+9,L-9,'rest of the Draco bitstream (%d bytes)'%(L-9),elide=True)
    elif t==b'LEVL':
        lvl,sk,part,pc,res,fv,vc=struct.unpack('<BBHHHII',b[p:p+16])
        row(p,1,'level %d'%lvl); row(p+1,1,'split_kind 0 (vertex range)'); row(p+2,2,'part %d'%part)
        row(p+4,2,'part_count %d'%pc); row(p+6,2,'reserved 0'); row(p+8,4,'first_vertex %d'%fv)
        row(p+12,4,'vertex_count %d (new vertices of level %d)'%(vc,lvl))
        row(p+16,4,'zstd frame magic 28 b5 2f fd')
        row(p+20,L-20,'rest of the zstd frame (%d bytes; content = 3 x %d planar zigzag varints)'%(L-20,vc),elide=True)
    crc=struct.unpack('<I',b[p+L:p+L+4])[0]
    assert crc==zlib.crc32(b[pos:p+L])
    row(p+L,4,'CRC-32 0x%08X of the %d bytes from offset %06x'%(crc,8+L,pos))
    pos=p+L+4; idx+=1
out.append("```")
print('\n'.join(out))
