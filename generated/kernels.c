/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) kernels_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f10 CASADI_PREFIX(f10)
#define casadi_f100 CASADI_PREFIX(f100)
#define casadi_f101 CASADI_PREFIX(f101)
#define casadi_f102 CASADI_PREFIX(f102)
#define casadi_f103 CASADI_PREFIX(f103)
#define casadi_f104 CASADI_PREFIX(f104)
#define casadi_f105 CASADI_PREFIX(f105)
#define casadi_f106 CASADI_PREFIX(f106)
#define casadi_f107 CASADI_PREFIX(f107)
#define casadi_f108 CASADI_PREFIX(f108)
#define casadi_f109 CASADI_PREFIX(f109)
#define casadi_f11 CASADI_PREFIX(f11)
#define casadi_f110 CASADI_PREFIX(f110)
#define casadi_f111 CASADI_PREFIX(f111)
#define casadi_f112 CASADI_PREFIX(f112)
#define casadi_f113 CASADI_PREFIX(f113)
#define casadi_f114 CASADI_PREFIX(f114)
#define casadi_f115 CASADI_PREFIX(f115)
#define casadi_f116 CASADI_PREFIX(f116)
#define casadi_f117 CASADI_PREFIX(f117)
#define casadi_f118 CASADI_PREFIX(f118)
#define casadi_f119 CASADI_PREFIX(f119)
#define casadi_f12 CASADI_PREFIX(f12)
#define casadi_f120 CASADI_PREFIX(f120)
#define casadi_f121 CASADI_PREFIX(f121)
#define casadi_f122 CASADI_PREFIX(f122)
#define casadi_f123 CASADI_PREFIX(f123)
#define casadi_f124 CASADI_PREFIX(f124)
#define casadi_f125 CASADI_PREFIX(f125)
#define casadi_f126 CASADI_PREFIX(f126)
#define casadi_f127 CASADI_PREFIX(f127)
#define casadi_f128 CASADI_PREFIX(f128)
#define casadi_f129 CASADI_PREFIX(f129)
#define casadi_f13 CASADI_PREFIX(f13)
#define casadi_f130 CASADI_PREFIX(f130)
#define casadi_f131 CASADI_PREFIX(f131)
#define casadi_f14 CASADI_PREFIX(f14)
#define casadi_f15 CASADI_PREFIX(f15)
#define casadi_f16 CASADI_PREFIX(f16)
#define casadi_f17 CASADI_PREFIX(f17)
#define casadi_f18 CASADI_PREFIX(f18)
#define casadi_f19 CASADI_PREFIX(f19)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f20 CASADI_PREFIX(f20)
#define casadi_f21 CASADI_PREFIX(f21)
#define casadi_f22 CASADI_PREFIX(f22)
#define casadi_f23 CASADI_PREFIX(f23)
#define casadi_f24 CASADI_PREFIX(f24)
#define casadi_f25 CASADI_PREFIX(f25)
#define casadi_f26 CASADI_PREFIX(f26)
#define casadi_f27 CASADI_PREFIX(f27)
#define casadi_f28 CASADI_PREFIX(f28)
#define casadi_f29 CASADI_PREFIX(f29)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f30 CASADI_PREFIX(f30)
#define casadi_f31 CASADI_PREFIX(f31)
#define casadi_f32 CASADI_PREFIX(f32)
#define casadi_f33 CASADI_PREFIX(f33)
#define casadi_f34 CASADI_PREFIX(f34)
#define casadi_f35 CASADI_PREFIX(f35)
#define casadi_f36 CASADI_PREFIX(f36)
#define casadi_f37 CASADI_PREFIX(f37)
#define casadi_f38 CASADI_PREFIX(f38)
#define casadi_f39 CASADI_PREFIX(f39)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f40 CASADI_PREFIX(f40)
#define casadi_f41 CASADI_PREFIX(f41)
#define casadi_f42 CASADI_PREFIX(f42)
#define casadi_f43 CASADI_PREFIX(f43)
#define casadi_f44 CASADI_PREFIX(f44)
#define casadi_f45 CASADI_PREFIX(f45)
#define casadi_f46 CASADI_PREFIX(f46)
#define casadi_f47 CASADI_PREFIX(f47)
#define casadi_f48 CASADI_PREFIX(f48)
#define casadi_f49 CASADI_PREFIX(f49)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f50 CASADI_PREFIX(f50)
#define casadi_f51 CASADI_PREFIX(f51)
#define casadi_f52 CASADI_PREFIX(f52)
#define casadi_f53 CASADI_PREFIX(f53)
#define casadi_f54 CASADI_PREFIX(f54)
#define casadi_f55 CASADI_PREFIX(f55)
#define casadi_f56 CASADI_PREFIX(f56)
#define casadi_f57 CASADI_PREFIX(f57)
#define casadi_f58 CASADI_PREFIX(f58)
#define casadi_f59 CASADI_PREFIX(f59)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f60 CASADI_PREFIX(f60)
#define casadi_f61 CASADI_PREFIX(f61)
#define casadi_f62 CASADI_PREFIX(f62)
#define casadi_f63 CASADI_PREFIX(f63)
#define casadi_f64 CASADI_PREFIX(f64)
#define casadi_f65 CASADI_PREFIX(f65)
#define casadi_f66 CASADI_PREFIX(f66)
#define casadi_f67 CASADI_PREFIX(f67)
#define casadi_f68 CASADI_PREFIX(f68)
#define casadi_f69 CASADI_PREFIX(f69)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f70 CASADI_PREFIX(f70)
#define casadi_f71 CASADI_PREFIX(f71)
#define casadi_f72 CASADI_PREFIX(f72)
#define casadi_f73 CASADI_PREFIX(f73)
#define casadi_f74 CASADI_PREFIX(f74)
#define casadi_f75 CASADI_PREFIX(f75)
#define casadi_f76 CASADI_PREFIX(f76)
#define casadi_f77 CASADI_PREFIX(f77)
#define casadi_f78 CASADI_PREFIX(f78)
#define casadi_f79 CASADI_PREFIX(f79)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_f80 CASADI_PREFIX(f80)
#define casadi_f81 CASADI_PREFIX(f81)
#define casadi_f82 CASADI_PREFIX(f82)
#define casadi_f83 CASADI_PREFIX(f83)
#define casadi_f84 CASADI_PREFIX(f84)
#define casadi_f85 CASADI_PREFIX(f85)
#define casadi_f86 CASADI_PREFIX(f86)
#define casadi_f87 CASADI_PREFIX(f87)
#define casadi_f88 CASADI_PREFIX(f88)
#define casadi_f89 CASADI_PREFIX(f89)
#define casadi_f9 CASADI_PREFIX(f9)
#define casadi_f90 CASADI_PREFIX(f90)
#define casadi_f91 CASADI_PREFIX(f91)
#define casadi_f92 CASADI_PREFIX(f92)
#define casadi_f93 CASADI_PREFIX(f93)
#define casadi_f94 CASADI_PREFIX(f94)
#define casadi_f95 CASADI_PREFIX(f95)
#define casadi_f96 CASADI_PREFIX(f96)
#define casadi_f97 CASADI_PREFIX(f97)
#define casadi_f98 CASADI_PREFIX(f98)
#define casadi_f99 CASADI_PREFIX(f99)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s10 CASADI_PREFIX(s10)
#define casadi_s11 CASADI_PREFIX(s11)
#define casadi_s12 CASADI_PREFIX(s12)
#define casadi_s13 CASADI_PREFIX(s13)
#define casadi_s14 CASADI_PREFIX(s14)
#define casadi_s15 CASADI_PREFIX(s15)
#define casadi_s16 CASADI_PREFIX(s16)
#define casadi_s17 CASADI_PREFIX(s17)
#define casadi_s18 CASADI_PREFIX(s18)
#define casadi_s19 CASADI_PREFIX(s19)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s20 CASADI_PREFIX(s20)
#define casadi_s21 CASADI_PREFIX(s21)
#define casadi_s22 CASADI_PREFIX(s22)
#define casadi_s23 CASADI_PREFIX(s23)
#define casadi_s24 CASADI_PREFIX(s24)
#define casadi_s25 CASADI_PREFIX(s25)
#define casadi_s26 CASADI_PREFIX(s26)
#define casadi_s27 CASADI_PREFIX(s27)
#define casadi_s28 CASADI_PREFIX(s28)
#define casadi_s29 CASADI_PREFIX(s29)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s30 CASADI_PREFIX(s30)
#define casadi_s31 CASADI_PREFIX(s31)
#define casadi_s32 CASADI_PREFIX(s32)
#define casadi_s33 CASADI_PREFIX(s33)
#define casadi_s34 CASADI_PREFIX(s34)
#define casadi_s35 CASADI_PREFIX(s35)
#define casadi_s36 CASADI_PREFIX(s36)
#define casadi_s37 CASADI_PREFIX(s37)
#define casadi_s38 CASADI_PREFIX(s38)
#define casadi_s39 CASADI_PREFIX(s39)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s40 CASADI_PREFIX(s40)
#define casadi_s41 CASADI_PREFIX(s41)
#define casadi_s42 CASADI_PREFIX(s42)
#define casadi_s43 CASADI_PREFIX(s43)
#define casadi_s44 CASADI_PREFIX(s44)
#define casadi_s45 CASADI_PREFIX(s45)
#define casadi_s46 CASADI_PREFIX(s46)
#define casadi_s47 CASADI_PREFIX(s47)
#define casadi_s48 CASADI_PREFIX(s48)
#define casadi_s49 CASADI_PREFIX(s49)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s50 CASADI_PREFIX(s50)
#define casadi_s51 CASADI_PREFIX(s51)
#define casadi_s52 CASADI_PREFIX(s52)
#define casadi_s53 CASADI_PREFIX(s53)
#define casadi_s54 CASADI_PREFIX(s54)
#define casadi_s55 CASADI_PREFIX(s55)
#define casadi_s56 CASADI_PREFIX(s56)
#define casadi_s57 CASADI_PREFIX(s57)
#define casadi_s58 CASADI_PREFIX(s58)
#define casadi_s59 CASADI_PREFIX(s59)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s60 CASADI_PREFIX(s60)
#define casadi_s61 CASADI_PREFIX(s61)
#define casadi_s62 CASADI_PREFIX(s62)
#define casadi_s63 CASADI_PREFIX(s63)
#define casadi_s64 CASADI_PREFIX(s64)
#define casadi_s65 CASADI_PREFIX(s65)
#define casadi_s66 CASADI_PREFIX(s66)
#define casadi_s67 CASADI_PREFIX(s67)
#define casadi_s68 CASADI_PREFIX(s68)
#define casadi_s69 CASADI_PREFIX(s69)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s70 CASADI_PREFIX(s70)
#define casadi_s71 CASADI_PREFIX(s71)
#define casadi_s72 CASADI_PREFIX(s72)
#define casadi_s73 CASADI_PREFIX(s73)
#define casadi_s8 CASADI_PREFIX(s8)
#define casadi_s9 CASADI_PREFIX(s9)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

#ifndef casadi_inf
  #define casadi_inf INFINITY
#endif

#ifndef casadi_nan
  #define casadi_nan NAN
#endif

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void kernels_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int kernels_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int kernels_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {7, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {4, 1, 1};
static const casadi_int casadi_s3[3] = {1, 1, 1};
static const casadi_int casadi_s4[3] = {2, 1, 1};
static const casadi_int casadi_s5[3] = {10, 1, 1};
static const casadi_int casadi_s6[3] = {24, 1, 1};
static const casadi_int casadi_s7[3] = {6, 1, 1};
static const casadi_int casadi_s8[3] = {18, 1, 1};
static const casadi_int casadi_s9[3] = {49, 1, 1};
static const casadi_int casadi_s10[3] = {190, 1, 1};
static const casadi_int casadi_s11[3] = {9, 1, 1};
static const casadi_int casadi_s12[3] = {3, 4096, 1};
static const casadi_int casadi_s13[3] = {1, 4096, 1};
static const casadi_int casadi_s14[3] = {9, 4096, 1};
static const casadi_int casadi_s15[3] = {6, 4096, 1};
static const casadi_int casadi_s16[3] = {3, 128, 1};
static const casadi_int casadi_s17[3] = {1, 128, 1};
static const casadi_int casadi_s18[3] = {9, 128, 1};
static const casadi_int casadi_s19[3] = {6, 128, 1};
static const casadi_int casadi_s20[3] = {5, 1, 1};
static const casadi_int casadi_s21[3] = {5, 4096, 1};
static const casadi_int casadi_s22[3] = {7, 4096, 1};
static const casadi_int casadi_s23[3] = {4, 4096, 1};
static const casadi_int casadi_s24[3] = {5, 128, 1};
static const casadi_int casadi_s25[3] = {7, 128, 1};
static const casadi_int casadi_s26[3] = {4, 128, 1};
static const casadi_int casadi_s27[3] = {11, 1, 1};
static const casadi_int casadi_s28[3] = {11, 4096, 1};
static const casadi_int casadi_s29[3] = {11, 128, 1};
static const casadi_int casadi_s30[3] = {15, 1, 1};
static const casadi_int casadi_s31[3] = {15, 4096, 1};
static const casadi_int casadi_s32[3] = {15, 128, 1};
static const casadi_int casadi_s33[3] = {16, 1, 1};
static const casadi_int casadi_s34[3] = {49, 4096, 1};
static const casadi_int casadi_s35[3] = {2, 4096, 1};
static const casadi_int casadi_s36[3] = {16, 4096, 1};
static const casadi_int casadi_s37[3] = {10, 4096, 1};
static const casadi_int casadi_s38[3] = {24, 4096, 1};
static const casadi_int casadi_s39[3] = {49, 128, 1};
static const casadi_int casadi_s40[3] = {2, 128, 1};
static const casadi_int casadi_s41[3] = {16, 128, 1};
static const casadi_int casadi_s42[3] = {10, 128, 1};
static const casadi_int casadi_s43[3] = {24, 128, 1};
static const casadi_int casadi_s44[3] = {21, 1, 1};
static const casadi_int casadi_s45[3] = {21, 4096, 1};
static const casadi_int casadi_s46[3] = {21, 128, 1};
static const casadi_int casadi_s47[3] = {13, 1, 1};
static const casadi_int casadi_s48[3] = {13, 4096, 1};
static const casadi_int casadi_s49[3] = {13, 128, 1};
static const casadi_int casadi_s50[3] = {37, 1, 1};
static const casadi_int casadi_s51[3] = {37, 4096, 1};
static const casadi_int casadi_s52[3] = {37, 128, 1};
static const casadi_int casadi_s53[3] = {25, 1, 1};
static const casadi_int casadi_s54[3] = {25, 4096, 1};
static const casadi_int casadi_s55[3] = {25, 128, 1};
static const casadi_int casadi_s56[3] = {20, 1, 1};
static const casadi_int casadi_s57[3] = {20, 4096, 1};
static const casadi_int casadi_s58[3] = {20, 128, 1};
static const casadi_int casadi_s59[3] = {52, 1, 1};
static const casadi_int casadi_s60[3] = {52, 4096, 1};
static const casadi_int casadi_s61[3] = {52, 128, 1};
static const casadi_int casadi_s62[3] = {23, 1, 1};
static const casadi_int casadi_s63[3] = {23, 4096, 1};
static const casadi_int casadi_s64[3] = {23, 128, 1};
static const casadi_int casadi_s65[3] = {35, 1, 1};
static const casadi_int casadi_s66[3] = {35, 4096, 1};
static const casadi_int casadi_s67[3] = {35, 128, 1};
static const casadi_int casadi_s68[3] = {22, 1, 1};
static const casadi_int casadi_s69[3] = {22, 4096, 1};
static const casadi_int casadi_s70[3] = {22, 128, 1};
static const casadi_int casadi_s71[3] = {14, 1, 1};
static const casadi_int casadi_s72[3] = {14, 4096, 1};
static const casadi_int casadi_s73[3] = {14, 128, 1};

/* pose:(geom[7],h[3],alpha[3])->(theta[4],psi,s[2],points[10],theta_lower[2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a03=(a01*a02);
  a03=(-a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a00);
  a05=(a02*a05);
  a05=(a04-a05);
  a03=atan2(a03,a05);
  a06=arg[1]? arg[1][0] : 0;
  a07=arg[1]? arg[1][1] : 0;
  a08=(a06-a07);
  a09=arg[0]? arg[0][4] : 0;
  a10=arg[2]? arg[2][0] : 0;
  a10=cos(a10);
  a11=arg[2]? arg[2][1] : 0;
  a11=cos(a11);
  a12=(a10-a11);
  a12=(a09*a12);
  a08=(a08+a12);
  a05=casadi_sq(a05);
  a01=casadi_sq(a01);
  a12=casadi_sq(a02);
  a01=(a01*a12);
  a05=(a05+a01);
  a05=sqrt(a05);
  a08=(a08/a05);
  a05=asin(a08);
  a01=(a03+a05);
  a12=(-a01);
  if (res[0]!=0) res[0][0]=a12;
  a00=(a01-a00);
  a12=(-a00);
  if (res[0]!=0) res[0][1]=a12;
  a12=arg[0]? arg[0][6] : 0;
  a13=sin(a12);
  a14=arg[0]? arg[0][3] : 0;
  a15=(a13*a14);
  a16=arg[0]? arg[0][2] : 0;
  a17=cos(a12);
  a17=(a14*a17);
  a17=(a16-a17);
  a15=atan2(a15,a17);
  a18=sin(a00);
  a18=(a02*a18);
  a07=(a18-a07);
  a19=arg[1]? arg[1][2] : 0;
  a07=(a07+a19);
  a19=arg[2]? arg[2][2] : 0;
  a19=cos(a19);
  a11=(a11-a19);
  a11=(a09*a11);
  a07=(a07-a11);
  a17=casadi_sq(a17);
  a13=casadi_sq(a13);
  a11=casadi_sq(a14);
  a13=(a13*a11);
  a17=(a17+a13);
  a17=sqrt(a17);
  a07=(a07/a17);
  a17=asin(a07);
  a13=(a15-a17);
  a11=-3.1415926535897931e+00;
  a13=(a13+a11);
  a19=(-a13);
  if (res[0]!=0) res[0][2]=a19;
  a13=(a13+a12);
  a13=(-a13);
  if (res[0]!=0) res[0][3]=a13;
  a11=(a12+a11);
  a13=asin(a07);
  a19=(a13-a15);
  a11=(a11-a19);
  a11=(a11-a01);
  if (res[1]!=0) res[1][0]=a11;
  a08=(-a08);
  if (res[2]!=0) res[2][0]=a08;
  a07=(-a07);
  if (res[2]!=0) res[2][1]=a07;
  a07=0.;
  if (res[3]!=0) res[3][0]=a07;
  a10=(a10*a09);
  a06=(a06+a10);
  if (res[3]!=0) res[3][1]=a06;
  a10=cos(a01);
  a10=(a04*a10);
  a00=cos(a00);
  a02=(a02*a00);
  a02=(a10-a02);
  if (res[3]!=0) res[3][2]=a02;
  a01=sin(a01);
  a04=(a04*a01);
  a06=(a06-a04);
  a18=(a18+a06);
  if (res[3]!=0) res[3][3]=a18;
  a15=(a15+a12);
  a13=(a15-a13);
  a12=cos(a13);
  a12=(a14*a12);
  a12=(a10-a12);
  a18=cos(a19);
  a18=(a16*a18);
  a18=(a12+a18);
  if (res[3]!=0) res[3][4]=a18;
  a13=sin(a13);
  a14=(a14*a13);
  a14=(a06+a14);
  a19=sin(a19);
  a16=(a16*a19);
  a16=(a14+a16);
  if (res[3]!=0) res[3][5]=a16;
  if (res[3]!=0) res[3][6]=a12;
  if (res[3]!=0) res[3][7]=a14;
  if (res[3]!=0) res[3][8]=a10;
  if (res[3]!=0) res[3][9]=a06;
  a06=3.1415926535897931e+00;
  a06=(a06+a05);
  a06=(a06-a03);
  if (res[4]!=0) res[4][0]=a06;
  a17=(a17+a15);
  a17=(-a17);
  if (res[4]!=0) res[4][1]=a17;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pose_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pose_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pose_incref(void) {
}

CASADI_SYMBOL_EXPORT void pose_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pose_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int pose_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real pose_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "h";
    case 2: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "s";
    case 3: return "points";
    case 4: return "theta_lower";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s4;
    case 3: return casadi_s5;
    case 4: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pose_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* vertical:(geom[7],theta[2],angles[3],lam,loads[3],M_k)->(Z[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[1]? arg[1][1] : 0;
  a01=cos(a00);
  a02=arg[0]? arg[0][3] : 0;
  a03=(a01*a02);
  a04=arg[5]? arg[5][0] : 0;
  a05=(a03*a04);
  a06=arg[3]? arg[3][0] : 0;
  a07=arg[0]? arg[0][4] : 0;
  a08=(a06*a07);
  a09=arg[2]? arg[2][2] : 0;
  a09=sin(a09);
  a10=(a08*a09);
  a11=(a10*a04);
  a12=(a05+a11);
  a13=arg[0]? arg[0][0] : 0;
  a14=arg[1]? arg[1][0] : 0;
  a15=cos(a14);
  a13=(a13*a15);
  a15=arg[0]? arg[0][2] : 0;
  a16=arg[0]? arg[0][6] : 0;
  a00=(a00+a16);
  a00=cos(a00);
  a15=(a15*a00);
  a00=arg[4]? arg[4][1] : 0;
  a16=(a15*a00);
  a17=(a13*a16);
  a18=(a03*a00);
  a19=arg[0]? arg[0][1] : 0;
  a20=arg[0]? arg[0][5] : 0;
  a14=(a14+a20);
  a14=cos(a14);
  a19=(a19*a14);
  a14=(a18*a19);
  a17=(a17+a14);
  a14=(a13*a18);
  a17=(a17-a14);
  a14=(a16*a19);
  a17=(a17-a14);
  a12=(a12+a17);
  a14=(a15*a04);
  a12=(a12-a14);
  a20=(a10*a13);
  a21=(a20*a00);
  a12=(a12-a21);
  a22=(a10*a19);
  a23=(a22*a00);
  a24=(2.*a23);
  a12=(a12+a24);
  a24=arg[4]? arg[4][0] : 0;
  a25=(a22*a24);
  a12=(a12+a25);
  a25=arg[2]? arg[2][1] : 0;
  a25=sin(a25);
  a26=(a08*a15);
  a27=(a25*a26);
  a28=(a27*a24);
  a12=(a12+a28);
  a28=arg[4]? arg[4][2] : 0;
  a28=(a24*a28);
  a29=(a28*a19);
  a12=(a12+a29);
  a29=(2.*a08);
  a30=(a25*a29);
  a31=(a30*a16);
  a12=(a12+a31);
  a31=(a19*a04);
  a12=(a12+a31);
  a31=(a08*a04);
  a32=(a25*a31);
  a12=(a12-a32);
  a32=(a28*a08);
  a33=(a25*a32);
  a12=(a12-a33);
  a33=(a15*a19);
  a34=(a33*a24);
  a12=(a12-a34);
  a06=casadi_sq(a06);
  a09=(a09*a06);
  a07=casadi_sq(a07);
  a09=(a09*a07);
  a07=(a25*a09);
  a06=3.;
  a06=(a06*a00);
  a34=(a07*a06);
  a12=(a12-a34);
  a34=(a07*a24);
  a12=(a12-a34);
  a30=(a18*a30);
  a12=(a12-a30);
  a22=(a22+a27);
  a27=arg[2]? arg[2][0] : 0;
  a27=sin(a27);
  a09=(a09*a27);
  a22=(a22+a09);
  a30=(a13*a15);
  a22=(a22+a30);
  a22=(a22-a20);
  a26=(a26*a27);
  a22=(a22-a26);
  a22=(a22-a33);
  a22=(a22-a07);
  a19=(a03*a19);
  a22=(a22+a19);
  a08=(a03*a08);
  a19=(a27*a08);
  a22=(a22+a19);
  a19=(a03*a13);
  a22=(a22-a19);
  a25=(a25*a08);
  a22=(a22-a25);
  a12=(a12/a22);
  if (res[0]!=0) res[0][0]=a12;
  a14=(a14+a23);
  a14=(a14+a17);
  a14=(a14-a05);
  a14=(a14-a11);
  a11=-2.;
  a11=(a11*a21);
  a14=(a14+a11);
  a06=(a09*a06);
  a14=(a14+a06);
  a09=(a09*a24);
  a14=(a14+a09);
  a31=(a31*a27);
  a14=(a14+a31);
  a32=(a32*a27);
  a14=(a14+a32);
  a27=(a27*a29);
  a18=(a18*a27);
  a14=(a14+a18);
  a30=(a30*a24);
  a14=(a14+a30);
  a20=(a20*a24);
  a14=(a14-a20);
  a26=(a26*a24);
  a14=(a14-a26);
  a26=(a13*a28);
  a14=(a14-a26);
  a13=(a13*a04);
  a14=(a14-a13);
  a27=(a16*a27);
  a14=(a14-a27);
  a14=(a14/a22);
  if (res[0]!=0) res[0][1]=a14;
  a24=(a01*a24);
  a24=(a24*a02);
  a28=(a28+a16);
  a28=(a28+a04);
  a24=(a24-a28);
  a01=(a01*a00);
  a01=(a01*a02);
  a24=(a24+a01);
  a03=(a03+a10);
  a03=(a03-a15);
  a24=(a24/a03);
  if (res[0]!=0) res[0][2]=a24;
  return 0;
}

CASADI_SYMBOL_EXPORT int vertical(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int vertical_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void vertical_release(int mem) {
}

CASADI_SYMBOL_EXPORT void vertical_incref(void) {
}

CASADI_SYMBOL_EXPORT void vertical_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int vertical_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int vertical_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real vertical_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* vertical_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "lam";
    case 4: return "loads";
    case 5: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* vertical_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Z";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* vertical_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s1;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* vertical_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int vertical_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int vertical_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pressed_A:(geom[7],theta[2],angles[3],loads[3],M_k,T[3])->(N[3],T_pressed) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67;
  a00=arg[2]? arg[2][2] : 0;
  a01=cos(a00);
  a02=arg[0]? arg[0][4] : 0;
  a03=(a01*a02);
  a04=arg[0]? arg[0][2] : 0;
  a05=arg[1]? arg[1][1] : 0;
  a06=arg[0]? arg[0][6] : 0;
  a06=(a05+a06);
  a07=sin(a06);
  a07=(a04*a07);
  a08=(a03+a07);
  a09=arg[0]? arg[0][3] : 0;
  a10=sin(a05);
  a10=(a09*a10);
  a08=(a08-a10);
  a11=arg[5]? arg[5][2] : 0;
  a12=(a01*a11);
  a13=(a08*a12);
  a14=arg[4]? arg[4][0] : 0;
  a13=(a13-a14);
  a05=cos(a05);
  a09=(a09*a05);
  a05=arg[3]? arg[3][0] : 0;
  a15=(a09*a05);
  a13=(a13+a15);
  a00=sin(a00);
  a15=(a00*a02);
  a16=(a09+a15);
  a06=cos(a06);
  a04=(a04*a06);
  a16=(a16-a04);
  a11=(a00*a11);
  a06=(a16*a11);
  a13=(a13+a06);
  a06=arg[3]? arg[3][2] : 0;
  a06=(a05*a06);
  a13=(a13-a06);
  a06=arg[3]? arg[3][1] : 0;
  a17=(a04-a09);
  a17=(a06*a17);
  a13=(a13-a17);
  a17=arg[2]? arg[2][0] : 0;
  a18=sin(a17);
  a19=casadi_sq(a18);
  a20=arg[2]? arg[2][1] : 0;
  a21=cos(a20);
  a22=(a15*a21);
  a23=(a19*a22);
  a17=cos(a17);
  a24=casadi_sq(a17);
  a22=(a24*a22);
  a25=(a23+a22);
  a20=sin(a20);
  a26=(a03*a20);
  a27=(a19*a26);
  a25=(a25-a27);
  a26=(a24*a26);
  a25=(a25-a26);
  a28=(a17*a21);
  a29=arg[0]? arg[0][1] : 0;
  a30=arg[1]? arg[1][0] : 0;
  a31=arg[0]? arg[0][5] : 0;
  a31=(a30+a31);
  a32=cos(a31);
  a32=(a29*a32);
  a33=(a28*a32);
  a34=(a01*a33);
  a25=(a25+a34);
  a34=(a20*a18);
  a35=arg[0]? arg[0][0] : 0;
  a36=cos(a30);
  a36=(a35*a36);
  a37=(a01*a36);
  a38=(a34*a37);
  a25=(a25+a38);
  a30=sin(a30);
  a35=(a35*a30);
  a30=(a00*a35);
  a38=(a28*a30);
  a25=(a25+a38);
  a31=sin(a31);
  a29=(a29*a31);
  a31=(a17*a20);
  a38=(a01*a31);
  a39=(a29*a38);
  a25=(a25+a39);
  a39=(a00*a18);
  a40=(a20*a29);
  a41=(a39*a40);
  a25=(a25+a41);
  a41=(a21*a32);
  a42=(a39*a41);
  a25=(a25+a42);
  a38=(a35*a38);
  a25=(a25-a38);
  a38=(a21*a36);
  a39=(a38*a39);
  a25=(a25-a39);
  a25=(a13*a25);
  a39=arg[5]? arg[5][1] : 0;
  a42=(a21*a39);
  a12=(a42+a12);
  a43=(a00*a10);
  a44=(a18*a41);
  a45=(a43*a44);
  a46=(a18*a40);
  a47=(a43*a46);
  a45=(a45+a47);
  a47=(a01*a09);
  a48=(a47*a44);
  a45=(a45+a48);
  a48=(a47*a46);
  a45=(a45+a48);
  a48=(a00*a07);
  a49=(a48*a44);
  a45=(a45-a49);
  a49=(a48*a46);
  a45=(a45-a49);
  a49=(a01*a04);
  a44=(a49*a44);
  a45=(a45-a44);
  a46=(a49*a46);
  a45=(a45-a46);
  a46=(a03*a21);
  a44=(a09*a46);
  a50=(a24*a44);
  a50=(a45+a50);
  a51=(a10*a23);
  a50=(a50+a51);
  a51=(a10*a22);
  a50=(a50+a51);
  a51=(a43*a28);
  a52=(a35*a51);
  a50=(a50+a52);
  a52=(a47*a28);
  a53=(a35*a52);
  a50=(a50+a53);
  a53=(a18*a38);
  a54=(a48*a53);
  a50=(a50+a54);
  a54=(a49*a53);
  a50=(a50+a54);
  a44=(a19*a44);
  a50=(a50+a44);
  a46=(a04*a46);
  a44=(a24*a46);
  a50=(a50-a44);
  a23=(a07*a23);
  a50=(a50-a23);
  a22=(a07*a22);
  a50=(a50-a22);
  a22=(a28*a48);
  a23=(a35*a22);
  a50=(a50-a23);
  a23=(a28*a49);
  a44=(a35*a23);
  a50=(a50-a44);
  a44=(a43*a53);
  a50=(a50-a44);
  a53=(a47*a53);
  a50=(a50-a53);
  a46=(a19*a46);
  a50=(a50-a46);
  a50=(a12*a50);
  a25=(a25+a50);
  a39=(a20*a39);
  a11=(a39+a11);
  a11=(a11+a05);
  a05=3.;
  a05=(a05*a06);
  a11=(a11+a05);
  a05=(a48*a31);
  a50=(a29*a05);
  a46=(a49*a31);
  a53=(a29*a46);
  a44=(a50+a53);
  a54=(a48*a33);
  a44=(a44+a54);
  a55=(a49*a33);
  a44=(a44+a55);
  a56=(a43*a31);
  a57=(a29*a56);
  a44=(a44-a57);
  a58=(a47*a31);
  a59=(a29*a58);
  a44=(a44-a59);
  a60=(a43*a33);
  a44=(a44-a60);
  a61=(a47*a33);
  a44=(a44-a61);
  a62=(a20*a15);
  a63=(a10*a62);
  a64=(a24*a63);
  a44=(a44+a64);
  a64=(a09*a27);
  a44=(a44+a64);
  a64=(a09*a26);
  a44=(a44+a64);
  a64=(a35*a56);
  a44=(a44+a64);
  a64=(a35*a58);
  a44=(a44+a64);
  a64=(a34*a48);
  a65=(a36*a64);
  a44=(a44+a65);
  a65=(a34*a49);
  a66=(a36*a65);
  a44=(a44+a66);
  a63=(a19*a63);
  a44=(a44+a63);
  a62=(a07*a62);
  a63=(a24*a62);
  a44=(a44-a63);
  a27=(a04*a27);
  a44=(a44-a27);
  a26=(a04*a26);
  a44=(a44-a26);
  a26=(a35*a05);
  a44=(a44-a26);
  a26=(a35*a46);
  a44=(a44-a26);
  a26=(a43*a34);
  a27=(a36*a26);
  a44=(a44-a27);
  a34=(a34*a47);
  a27=(a36*a34);
  a44=(a44-a27);
  a62=(a19*a62);
  a44=(a44-a62);
  a44=(a11*a44);
  a25=(a25+a44);
  a44=(a20*a02);
  a62=(a32-a44);
  a39=(a62*a39);
  a39=(a39-a14);
  a14=(a36*a06);
  a39=(a39+a14);
  a32=(a32*a06);
  a39=(a39+a32);
  a32=(a21*a02);
  a06=(a32+a29);
  a42=(a42*a06);
  a39=(a39-a42);
  a64=(a64+a65);
  a64=(a64+a22);
  a64=(a64+a23);
  a64=(a64-a26);
  a64=(a64-a34);
  a64=(a64-a51);
  a64=(a64-a52);
  a64=(a39*a64);
  a25=(a25-a64);
  a64=(a18*a02);
  a64=(a36-a64);
  a34=(a17*a64);
  a26=(a17*a02);
  a65=(a35+a26);
  a42=(a18*a65);
  a34=(a34+a42);
  a42=(a01*a34);
  a42=(a28-a42);
  a14=(a21*a42);
  a62=(a62*a21);
  a06=(a20*a06);
  a62=(a62+a06);
  a06=(a62*a01);
  a27=(a17*a06);
  a14=(a14-a27);
  a08=(a00*a08);
  a16=(a01*a16);
  a08=(a08-a16);
  a16=(a08*a34);
  a27=(a18*a16);
  a14=(a14-a27);
  a14=(a20*a14);
  a65=(a17*a65);
  a64=(a18*a64);
  a65=(a65-a64);
  a64=(a08*a65);
  a06=(a06-a64);
  a34=(a00*a34);
  a34=(a31-a34);
  a06=(a06*a34);
  a14=(a14+a06);
  a06=(a62*a42);
  a34=(a16*a65);
  a06=(a06+a34);
  a06=(a00*a06);
  a14=(a14-a06);
  a16=(a17*a16);
  a42=(a20*a42);
  a16=(a16+a42);
  a42=(a17*a62);
  a42=(a42*a00);
  a16=(a16-a42);
  a16=(a21*a16);
  a14=(a14-a16);
  a16=(a24*a62);
  a16=(a16*a08);
  a14=(a14+a16);
  a08=(a18*a08);
  a62=(a62*a18);
  a65=(a21*a65);
  a62=(a62+a65);
  a08=(a08*a62);
  a14=(a14+a08);
  a25=(a25/a14);
  if (res[0]!=0) res[0][0]=a25;
  a25=(a48*a19);
  a08=(a49*a19);
  a62=(a25+a08);
  a65=(a24*a48);
  a62=(a62+a65);
  a16=(a24*a49);
  a62=(a62+a16);
  a42=(a47*a19);
  a62=(a62-a42);
  a06=(a24*a43);
  a62=(a62-a06);
  a34=(a24*a47);
  a62=(a62-a34);
  a64=(a43*a19);
  a62=(a62-a64);
  a62=(a39*a62);
  a27=(a25*a35);
  a63=(a25*a26);
  a27=(a27+a63);
  a63=(a08*a35);
  a27=(a27+a63);
  a63=(a08*a26);
  a27=(a27+a63);
  a63=(a65*a35);
  a27=(a27+a63);
  a63=(a16*a35);
  a27=(a27+a63);
  a63=casadi_sq(a17);
  a17=(a17*a63);
  a63=(a17*a15);
  a66=(a63*a07);
  a27=(a27+a66);
  a66=(a17*a03);
  a67=(a66*a04);
  a27=(a27+a67);
  a67=(a42*a35);
  a27=(a27-a67);
  a67=(a42*a26);
  a27=(a27-a67);
  a67=(a06*a35);
  a27=(a27-a67);
  a67=(a34*a35);
  a27=(a27-a67);
  a67=(a63*a10);
  a27=(a27-a67);
  a66=(a66*a09);
  a27=(a27-a66);
  a66=(a35*a64);
  a27=(a27-a66);
  a66=(a26*a64);
  a27=(a27-a66);
  a27=(a12*a27);
  a62=(a62+a27);
  a27=casadi_sq(a18);
  a27=(a18*a27);
  a03=(a27*a03);
  a63=(a63-a03);
  a66=(a24*a37);
  a63=(a63+a66);
  a66=(a24*a30);
  a63=(a63+a66);
  a26=(a26*a19);
  a66=(a26*a00);
  a63=(a63+a66);
  a66=(a19*a37);
  a63=(a63+a66);
  a66=(a19*a30);
  a63=(a63+a66);
  a02=(a18*a02);
  a66=(a24*a02);
  a67=(a66*a01);
  a63=(a63-a67);
  a63=(a13*a63);
  a62=(a62-a63);
  a63=(a06*a02);
  a67=(a34*a02);
  a63=(a63+a67);
  a25=(a25*a36);
  a63=(a63+a25);
  a08=(a08*a36);
  a63=(a63+a08);
  a08=(a65*a36);
  a63=(a63+a08);
  a08=(a16*a36);
  a63=(a63+a08);
  a09=(a03*a09);
  a63=(a63+a09);
  a15=(a27*a15);
  a10=(a15*a10);
  a63=(a63+a10);
  a42=(a42*a36);
  a63=(a63-a42);
  a06=(a06*a36);
  a63=(a63-a06);
  a34=(a34*a36);
  a63=(a63-a34);
  a65=(a65*a02);
  a63=(a63-a65);
  a16=(a16*a02);
  a63=(a63-a16);
  a03=(a03*a04);
  a63=(a63-a03);
  a15=(a15*a07);
  a63=(a63-a15);
  a64=(a36*a64);
  a63=(a63-a64);
  a63=(a11*a63);
  a62=(a62-a63);
  a62=(a62/a14);
  if (res[0]!=0) res[0][1]=a62;
  a62=(a13/a14);
  a63=(a20*a35);
  a64=(a24*a63);
  a15=(a24*a38);
  a64=(a64+a15);
  a17=(a17*a44);
  a64=(a64+a17);
  a26=(a26*a20);
  a64=(a64+a26);
  a26=(a63*a19);
  a64=(a64+a26);
  a38=(a19*a38);
  a64=(a64+a38);
  a38=(a24*a40);
  a64=(a64-a38);
  a24=(a24*a41);
  a64=(a64-a24);
  a27=(a27*a32);
  a64=(a64-a27);
  a66=(a66*a21);
  a64=(a64-a66);
  a66=(a19*a40);
  a64=(a64-a66);
  a19=(a19*a41);
  a64=(a64-a19);
  a62=(a62*a64);
  if (res[0]!=0) res[0][2]=a62;
  a21=(a18*a21);
  a62=(a21*a48);
  a64=(a21*a49);
  a19=(a62+a64);
  a19=(a19+a56);
  a19=(a19+a58);
  a66=(a21*a43);
  a19=(a19-a66);
  a27=(a21*a47);
  a19=(a19-a27);
  a19=(a19-a05);
  a19=(a19-a46);
  a39=(a39*a19);
  a01=(a01*a18);
  a19=(a63*a01);
  a33=(a00*a33);
  a19=(a19+a33);
  a37=(a37*a31);
  a19=(a19+a37);
  a21=(a21*a30);
  a19=(a19-a21);
  a40=(a01*a40);
  a19=(a19-a40);
  a01=(a01*a41);
  a19=(a19-a01);
  a29=(a00*a29);
  a29=(a29*a31);
  a19=(a19+a29);
  a00=(a00*a36);
  a00=(a00*a28);
  a19=(a19-a00);
  a13=(a13*a19);
  a39=(a39+a13);
  a57=(a57+a59);
  a57=(a57+a60);
  a57=(a57+a61);
  a57=(a57-a50);
  a57=(a57-a53);
  a57=(a57-a54);
  a57=(a57-a55);
  a62=(a62*a35);
  a57=(a57+a62);
  a64=(a64*a35);
  a57=(a57+a64);
  a22=(a36*a22);
  a57=(a57+a22);
  a23=(a36*a23);
  a57=(a57+a23);
  a66=(a66*a35);
  a57=(a57-a66);
  a27=(a27*a35);
  a57=(a57-a27);
  a51=(a36*a51);
  a57=(a57-a51);
  a52=(a36*a52);
  a57=(a57-a52);
  a12=(a12*a57);
  a39=(a39+a12);
  a63=(a63*a18);
  a48=(a63*a48);
  a45=(a45+a48);
  a49=(a63*a49);
  a45=(a45+a49);
  a05=(a36*a05);
  a45=(a45+a05);
  a46=(a36*a46);
  a45=(a45+a46);
  a43=(a63*a43);
  a45=(a45-a43);
  a63=(a63*a47);
  a45=(a45-a63);
  a56=(a36*a56);
  a45=(a45-a56);
  a36=(a36*a58);
  a45=(a45-a36);
  a11=(a11*a45);
  a39=(a39+a11);
  a39=(a39/a14);
  if (res[1]!=0) res[1][0]=a39;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pressed_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pressed_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pressed_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void pressed_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pressed_A_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pressed_A_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pressed_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "loads";
    case 4: return "M_k";
    case 5: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T_pressed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pressed_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pressed_B:(geom[7],theta[2],angles[3],loads[3],M_k,T[3])->(N[3],T_pressed) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58;
  a00=arg[2]? arg[2][0] : 0;
  a01=cos(a00);
  a02=arg[5]? arg[5][0] : 0;
  a03=(a01*a02);
  a04=arg[2]? arg[2][2] : 0;
  a05=cos(a04);
  a06=arg[5]? arg[5][2] : 0;
  a07=(a05*a06);
  a08=(a03+a07);
  a09=arg[0]? arg[0][2] : 0;
  a10=arg[1]? arg[1][1] : 0;
  a11=arg[0]? arg[0][6] : 0;
  a11=(a10+a11);
  a12=sin(a11);
  a12=(a09*a12);
  a04=sin(a04);
  a13=arg[0]? arg[0][4] : 0;
  a14=(a04*a13);
  a15=arg[2]? arg[2][1] : 0;
  a16=cos(a15);
  a17=casadi_sq(a16);
  a17=(a16*a17);
  a18=(a14*a17);
  a19=(a12*a18);
  a20=(a16*a13);
  a15=sin(a15);
  a21=casadi_sq(a15);
  a22=(a04*a12);
  a23=(a21*a22);
  a24=(a20*a23);
  a19=(a19+a24);
  a11=cos(a11);
  a09=(a09*a11);
  a11=(a05*a09);
  a24=(a21*a11);
  a25=(a20*a24);
  a19=(a19+a25);
  a25=(a05*a13);
  a26=(a25*a17);
  a27=(a09*a26);
  a19=(a19+a27);
  a27=arg[0]? arg[0][1] : 0;
  a28=arg[1]? arg[1][0] : 0;
  a29=arg[0]? arg[0][5] : 0;
  a29=(a28+a29);
  a30=sin(a29);
  a30=(a27*a30);
  a31=(a30*a23);
  a19=(a19+a31);
  a31=(a30*a24);
  a19=(a19+a31);
  a31=casadi_sq(a16);
  a32=(a31*a22);
  a33=(a30*a32);
  a19=(a19+a33);
  a33=(a31*a11);
  a34=(a30*a33);
  a19=(a19+a34);
  a34=arg[0]? arg[0][3] : 0;
  a35=sin(a10);
  a35=(a34*a35);
  a36=(a35*a18);
  a19=(a19-a36);
  a10=cos(a10);
  a34=(a34*a10);
  a26=(a34*a26);
  a19=(a19-a26);
  a26=(a04*a35);
  a10=(a21*a26);
  a36=(a20*a10);
  a19=(a19-a36);
  a36=(a05*a34);
  a37=(a21*a36);
  a38=(a20*a37);
  a19=(a19-a38);
  a38=(a30*a10);
  a19=(a19-a38);
  a38=(a30*a37);
  a19=(a19-a38);
  a38=(a26*a31);
  a39=(a30*a38);
  a19=(a19-a39);
  a39=(a36*a31);
  a40=(a30*a39);
  a19=(a19-a40);
  a19=(a08*a19);
  a40=cos(a28);
  a41=arg[0]? arg[0][0] : 0;
  a42=(a40*a41);
  a00=sin(a00);
  a43=(a00*a13);
  a44=(a42-a43);
  a02=(a00*a02);
  a45=(a44*a02);
  a28=sin(a28);
  a28=(a41*a28);
  a46=(a01*a13);
  a47=(a28+a46);
  a03=(a47*a03);
  a48=arg[4]? arg[4][0] : 0;
  a49=(a03+a48);
  a49=(a45-a49);
  a50=arg[3]? arg[3][1] : 0;
  a40=(a40*a50);
  a40=(a40*a41);
  a49=(a49+a40);
  a29=cos(a29);
  a40=(a29*a50);
  a40=(a40*a27);
  a49=(a49+a40);
  a40=(a23+a24);
  a40=(a40+a32);
  a40=(a40+a33);
  a40=(a40-a10);
  a40=(a40-a37);
  a40=(a40-a38);
  a40=(a40-a39);
  a49=(a49*a40);
  a19=(a19+a49);
  a49=(a25+a12);
  a49=(a49-a35);
  a07=(a49*a07);
  a07=(a07-a48);
  a40=arg[3]? arg[3][0] : 0;
  a41=(a34*a40);
  a07=(a07+a41);
  a41=(a34+a14);
  a41=(a41-a09);
  a06=(a04*a06);
  a51=(a41*a06);
  a07=(a07+a51);
  a51=arg[3]? arg[3][2] : 0;
  a51=(a40*a51);
  a07=(a07-a51);
  a51=(a09-a34);
  a51=(a50*a51);
  a07=(a07-a51);
  a51=casadi_sq(a15);
  a51=(a15*a51);
  a52=(a25*a51);
  a18=(a18-a52);
  a53=(a20*a21);
  a54=(a04*a53);
  a18=(a18+a54);
  a54=(a04*a30);
  a55=(a21*a54);
  a18=(a18+a55);
  a29=(a29*a27);
  a27=(a05*a29);
  a55=(a21*a27);
  a18=(a18+a55);
  a55=(a31*a54);
  a18=(a18+a55);
  a55=(a31*a27);
  a18=(a18+a55);
  a13=(a15*a13);
  a55=(a31*a13);
  a56=(a05*a55);
  a18=(a18-a56);
  a18=(a07*a18);
  a19=(a19-a18);
  a02=(a02+a06);
  a02=(a02+a40);
  a40=3.;
  a40=(a40*a50);
  a02=(a02+a40);
  a40=(a14*a51);
  a06=(a35*a40);
  a18=(a34*a52);
  a06=(a06+a18);
  a18=(a38*a13);
  a06=(a06+a18);
  a18=(a39*a13);
  a06=(a06+a18);
  a23=(a23*a29);
  a06=(a06+a23);
  a24=(a24*a29);
  a06=(a06+a24);
  a24=(a32*a29);
  a06=(a06+a24);
  a24=(a33*a29);
  a06=(a06+a24);
  a40=(a12*a40);
  a06=(a06-a40);
  a52=(a09*a52);
  a06=(a06-a52);
  a10=(a10*a29);
  a06=(a06-a10);
  a37=(a37*a29);
  a06=(a06-a37);
  a38=(a38*a29);
  a06=(a06-a38);
  a39=(a39*a29);
  a06=(a06-a39);
  a32=(a32*a13);
  a06=(a06-a32);
  a33=(a33*a13);
  a06=(a06-a33);
  a06=(a02*a06);
  a19=(a19-a06);
  a06=(a16*a01);
  a44=(a01*a44);
  a47=(a00*a47);
  a44=(a44+a47);
  a47=(a05*a44);
  a47=(a06-a47);
  a33=(a16*a47);
  a49=(a04*a49);
  a41=(a05*a41);
  a49=(a49-a41);
  a41=(a49*a44);
  a32=(a15*a41);
  a33=(a33-a32);
  a20=(a20+a30);
  a32=(a15*a20);
  a13=(a29-a13);
  a39=(a16*a13);
  a32=(a32+a39);
  a39=(a32*a05);
  a38=(a01*a39);
  a33=(a33-a38);
  a33=(a15*a33);
  a20=(a16*a20);
  a13=(a15*a13);
  a20=(a20-a13);
  a13=(a49*a20);
  a39=(a39-a13);
  a13=(a15*a01);
  a44=(a04*a44);
  a44=(a13-a44);
  a39=(a39*a44);
  a33=(a33+a39);
  a39=(a15*a47);
  a44=(a16*a41);
  a39=(a39+a44);
  a44=(a32*a04);
  a44=(a44*a01);
  a39=(a39-a44);
  a39=(a16*a39);
  a33=(a33-a39);
  a47=(a32*a47);
  a41=(a20*a41);
  a47=(a47+a41);
  a47=(a04*a47);
  a33=(a33-a47);
  a47=(a32*a49);
  a47=(a47*a06);
  a33=(a33+a47);
  a49=(a49*a00);
  a32=(a15*a32);
  a20=(a16*a20);
  a32=(a32+a20);
  a49=(a49*a32);
  a33=(a33+a49);
  a19=(a19/a33);
  a19=(-a19);
  if (res[0]!=0) res[0][0]=a19;
  a19=(a11*a13);
  a49=(a19*a42);
  a32=(a22*a13);
  a20=(a32*a42);
  a49=(a49+a20);
  a28=(a00*a28);
  a20=(a15*a28);
  a47=(a22*a20);
  a49=(a49+a47);
  a47=(a11*a20);
  a49=(a49+a47);
  a47=(a26*a13);
  a41=(a47*a42);
  a49=(a49-a41);
  a41=(a36*a13);
  a39=(a42*a41);
  a49=(a49-a39);
  a39=(a26*a20);
  a49=(a49-a39);
  a39=(a36*a20);
  a49=(a49-a39);
  a39=(a47*a29);
  a39=(a49+a39);
  a44=(a14*a01);
  a38=(a21*a44);
  a37=(a12*a38);
  a39=(a39+a37);
  a44=(a31*a44);
  a37=(a12*a44);
  a39=(a39+a37);
  a37=(a06*a22);
  a10=(a30*a37);
  a39=(a39+a10);
  a10=(a06*a11);
  a52=(a30*a10);
  a39=(a39+a52);
  a52=(a25*a01);
  a40=(a09*a52);
  a24=(a21*a40);
  a39=(a39+a24);
  a40=(a31*a40);
  a39=(a39+a40);
  a40=(a29*a41);
  a39=(a39+a40);
  a40=(a19*a29);
  a39=(a39-a40);
  a40=(a32*a29);
  a39=(a39-a40);
  a40=(a35*a38);
  a39=(a39-a40);
  a40=(a35*a44);
  a39=(a39-a40);
  a40=(a06*a26);
  a24=(a30*a40);
  a39=(a39-a24);
  a24=(a06*a36);
  a23=(a30*a24);
  a39=(a39-a23);
  a52=(a34*a52);
  a23=(a21*a52);
  a39=(a39-a23);
  a52=(a31*a52);
  a39=(a39-a52);
  a39=(a08*a39);
  a52=(a42*a50);
  a48=(a48+a03);
  a52=(a52-a48);
  a52=(a52+a45);
  a50=(a29*a50);
  a52=(a52+a50);
  a50=(a15*a00);
  a45=(a22*a50);
  a48=(a11*a50);
  a03=(a45+a48);
  a03=(a03+a37);
  a03=(a03+a10);
  a23=(a26*a50);
  a03=(a03-a23);
  a18=(a36*a50);
  a03=(a03-a18);
  a03=(a03-a40);
  a03=(a03-a24);
  a03=(a52*a03);
  a39=(a39+a03);
  a38=(a38+a44);
  a25=(a25*a00);
  a44=(a21*a25);
  a38=(a38-a44);
  a25=(a31*a25);
  a38=(a38-a25);
  a03=(a04*a20);
  a38=(a38+a03);
  a03=(a06*a54);
  a38=(a38+a03);
  a03=(a05*a42);
  a56=(a06*a03);
  a38=(a38+a56);
  a56=(a04*a13);
  a57=(a42*a56);
  a38=(a38+a57);
  a50=(a27*a50);
  a38=(a38+a50);
  a50=(a16*a05);
  a57=(a28*a50);
  a38=(a38+a57);
  a56=(a29*a56);
  a38=(a38-a56);
  a56=(a00*a30);
  a50=(a50*a56);
  a38=(a38-a50);
  a38=(a07*a38);
  a39=(a39-a38);
  a38=(a16*a28);
  a50=(a38*a22);
  a57=(a38*a11);
  a50=(a50+a57);
  a57=(a42*a37);
  a50=(a50+a57);
  a57=(a42*a10);
  a50=(a50+a57);
  a57=(a38*a26);
  a50=(a50-a57);
  a57=(a38*a36);
  a50=(a50-a57);
  a57=(a42*a40);
  a50=(a50-a57);
  a57=(a42*a24);
  a50=(a50-a57);
  a14=(a14*a00);
  a35=(a14*a35);
  a57=(a35*a21);
  a57=(a50+a57);
  a35=(a35*a31);
  a57=(a57+a35);
  a35=(a16*a56);
  a58=(a35*a26);
  a57=(a57+a58);
  a58=(a35*a36);
  a57=(a57+a58);
  a58=(a34*a44);
  a57=(a57+a58);
  a34=(a34*a25);
  a57=(a57+a34);
  a45=(a45*a29);
  a57=(a57+a45);
  a48=(a29*a48);
  a57=(a57+a48);
  a14=(a14*a12);
  a12=(a14*a21);
  a57=(a57-a12);
  a14=(a14*a31);
  a57=(a57-a14);
  a14=(a35*a22);
  a57=(a57-a14);
  a35=(a35*a11);
  a57=(a57-a35);
  a44=(a09*a44);
  a57=(a57-a44);
  a09=(a09*a25);
  a57=(a57-a09);
  a23=(a23*a29);
  a57=(a57-a23);
  a18=(a18*a29);
  a57=(a57-a18);
  a57=(a02*a57);
  a39=(a39-a57);
  a39=(a39/a33);
  if (res[0]!=0) res[0][1]=a39;
  a39=(a07/a33);
  a57=(a01*a42);
  a55=(a01*a55);
  a57=(a57+a55);
  a46=(a46*a51);
  a57=(a57+a46);
  a46=(a21*a28);
  a57=(a57+a46);
  a28=(a31*a28);
  a57=(a57+a28);
  a01=(a01*a29);
  a28=(a01*a21);
  a57=(a57-a28);
  a01=(a01*a31);
  a57=(a57-a01);
  a53=(a00*a53);
  a57=(a57-a53);
  a43=(a43*a17);
  a57=(a57-a43);
  a21=(a21*a56);
  a57=(a57-a21);
  a31=(a31*a56);
  a57=(a57-a31);
  a39=(a39*a57);
  if (res[0]!=0) res[0][2]=a39;
  a06=(a04*a06);
  a39=(a06*a29);
  a20=(a05*a20);
  a39=(a39+a20);
  a54=(a54*a13);
  a39=(a39+a54);
  a13=(a13*a03);
  a39=(a39+a13);
  a38=(a38*a04);
  a39=(a39-a38);
  a16=(a16*a00);
  a27=(a16*a27);
  a39=(a39-a27);
  a06=(a06*a42);
  a39=(a39-a06);
  a15=(a15*a56);
  a05=(a15*a05);
  a39=(a39-a05);
  a07=(a07*a39);
  a39=(a47*a30);
  a50=(a50+a39);
  a39=(a30*a41);
  a50=(a50+a39);
  a40=(a40*a29);
  a50=(a50+a40);
  a24=(a24*a29);
  a50=(a50+a24);
  a24=(a19*a30);
  a50=(a50-a24);
  a30=(a32*a30);
  a50=(a50-a30);
  a37=(a29*a37);
  a50=(a50-a37);
  a10=(a29*a10);
  a50=(a50-a10);
  a08=(a08*a50);
  a07=(a07+a08);
  a08=(a16*a26);
  a50=(a08*a29);
  a49=(a49+a50);
  a50=(a16*a36);
  a10=(a50*a29);
  a49=(a49+a10);
  a26=(a15*a26);
  a49=(a49+a26);
  a36=(a15*a36);
  a49=(a49+a36);
  a36=(a16*a22);
  a26=(a36*a29);
  a49=(a49-a26);
  a16=(a16*a11);
  a29=(a16*a29);
  a49=(a49-a29);
  a22=(a15*a22);
  a49=(a49-a22);
  a15=(a15*a11);
  a49=(a49-a15);
  a02=(a02*a49);
  a07=(a07+a02);
  a47=(a47+a36);
  a47=(a47+a16);
  a47=(a47+a41);
  a47=(a47-a19);
  a47=(a47-a32);
  a47=(a47-a08);
  a47=(a47-a50);
  a52=(a52*a47);
  a07=(a07+a52);
  a07=(a07/a33);
  if (res[1]!=0) res[1][0]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pressed_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pressed_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pressed_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void pressed_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pressed_B_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pressed_B_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pressed_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "loads";
    case 4: return "M_k";
    case 5: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T_pressed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pressed_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* pressed_C:(geom[7],theta[2],angles[3],loads[3],M_k,T[3])->(N[3],T_pressed) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64;
  a00=arg[2]? arg[2][0] : 0;
  a01=sin(a00);
  a02=arg[5]? arg[5][0] : 0;
  a03=(a01*a02);
  a04=arg[1]? arg[1][0] : 0;
  a05=cos(a04);
  a06=arg[0]? arg[0][0] : 0;
  a07=(a05*a06);
  a08=arg[0]? arg[0][4] : 0;
  a09=(a01*a08);
  a10=(a07-a09);
  a11=(a03*a10);
  a00=cos(a00);
  a02=(a00*a02);
  a12=sin(a04);
  a13=(a12*a06);
  a14=(a00*a08);
  a15=(a13+a14);
  a16=(a02*a15);
  a17=arg[2]? arg[2][1] : 0;
  a18=cos(a17);
  a19=arg[5]? arg[5][1] : 0;
  a20=(a18*a19);
  a21=(a18*a08);
  a22=arg[0]? arg[0][5] : 0;
  a04=(a04+a22);
  a22=sin(a04);
  a23=arg[0]? arg[0][1] : 0;
  a24=(a22*a23);
  a25=(a21+a24);
  a26=(a20*a25);
  a27=(a16+a26);
  a28=arg[4]? arg[4][0] : 0;
  a27=(a27+a28);
  a27=(a11-a27);
  a17=sin(a17);
  a19=(a17*a19);
  a04=cos(a04);
  a29=(a04*a23);
  a30=(a17*a08);
  a31=(a29-a30);
  a32=(a19*a31);
  a27=(a27+a32);
  a33=arg[3]? arg[3][1] : 0;
  a34=(a04*a33);
  a34=(a34*a23);
  a27=(a27+a34);
  a34=(a05*a33);
  a34=(a34*a06);
  a27=(a27+a34);
  a34=arg[2]? arg[2][2] : 0;
  a35=cos(a34);
  a36=casadi_sq(a35);
  a36=(a35*a36);
  a37=(a36*a30);
  a34=sin(a34);
  a38=casadi_sq(a34);
  a39=(a30*a38);
  a40=(a35*a39);
  a41=(a37+a40);
  a42=casadi_sq(a34);
  a42=(a34*a42);
  a43=(a21*a42);
  a41=(a41-a43);
  a44=casadi_sq(a35);
  a45=(a44*a21);
  a46=(a45*a34);
  a41=(a41-a46);
  a47=arg[0]? arg[0][2] : 0;
  a48=arg[1]? arg[1][1] : 0;
  a49=arg[0]? arg[0][6] : 0;
  a49=(a48+a49);
  a50=sin(a49);
  a50=(a47*a50);
  a51=(a50*a17);
  a52=(a44*a51);
  a41=(a41+a52);
  a49=cos(a49);
  a47=(a47*a49);
  a49=(a18*a47);
  a52=(a44*a49);
  a41=(a41+a52);
  a52=(a51*a38);
  a41=(a41+a52);
  a52=(a38*a49);
  a41=(a41+a52);
  a52=sin(a48);
  a53=arg[0]? arg[0][3] : 0;
  a54=(a52*a53);
  a55=(a54*a17);
  a56=(a44*a55);
  a41=(a41-a56);
  a48=cos(a48);
  a56=(a48*a53);
  a57=(a56*a18);
  a58=(a44*a57);
  a41=(a41-a58);
  a58=(a55*a38);
  a41=(a41-a58);
  a58=(a57*a38);
  a41=(a41-a58);
  a27=(a27*a41);
  a02=(a02+a20);
  a20=(a02*a23);
  a41=(a17*a22);
  a58=(a41*a38);
  a59=(a58*a50);
  a60=(a41*a44);
  a61=(a60*a50);
  a59=(a59+a61);
  a61=(a04*a18);
  a62=(a61*a38);
  a63=(a62*a50);
  a59=(a59+a63);
  a61=(a44*a61);
  a63=(a61*a50);
  a59=(a59+a63);
  a63=(a04*a21);
  a64=(a36*a63);
  a59=(a59+a64);
  a37=(a37*a22);
  a59=(a59+a37);
  a40=(a40*a22);
  a59=(a59+a40);
  a40=(a58*a54);
  a59=(a59-a40);
  a40=(a60*a54);
  a59=(a59-a40);
  a40=(a62*a54);
  a59=(a59-a40);
  a40=(a61*a54);
  a59=(a59-a40);
  a63=(a35*a63);
  a63=(a63*a38);
  a59=(a59+a63);
  a20=(a20*a59);
  a27=(a27+a20);
  a03=(a03+a19);
  a19=arg[3]? arg[3][0] : 0;
  a03=(a03+a19);
  a20=3.;
  a20=(a20*a33);
  a03=(a03+a20);
  a20=(a03*a23);
  a59=(a56*a58);
  a63=(a56*a60);
  a59=(a59+a63);
  a63=(a56*a62);
  a59=(a59+a63);
  a63=(a56*a61);
  a59=(a59+a63);
  a43=(a04*a43);
  a59=(a59+a43);
  a04=(a04*a46);
  a59=(a59+a04);
  a22=(a30*a22);
  a04=(a42*a22);
  a59=(a59+a04);
  a58=(a58*a47);
  a59=(a59-a58);
  a60=(a60*a47);
  a59=(a59-a60);
  a60=(a62*a47);
  a59=(a59-a60);
  a60=(a61*a47);
  a59=(a59-a60);
  a22=(a44*a22);
  a22=(a22*a34);
  a59=(a59+a22);
  a20=(a20*a59);
  a27=(a27+a20);
  a20=arg[3]? arg[3][2] : 0;
  a20=(a19*a20);
  a20=(a28+a20);
  a59=(a47-a56);
  a59=(a33*a59);
  a20=(a20+a59);
  a48=(a48*a19);
  a48=(a48*a53);
  a20=(a20-a48);
  a23=(a20*a23);
  a41=(a41+a62);
  a41=(a41+a61);
  a23=(a23*a41);
  a27=(a27+a23);
  a23=(a18*a00);
  a10=(a00*a10);
  a15=(a01*a15);
  a10=(a10+a15);
  a15=(a35*a10);
  a41=(a23-a15);
  a61=(a18*a41);
  a31=(a18*a31);
  a25=(a25*a17);
  a31=(a31+a25);
  a25=(a35*a31);
  a62=(a00*a25);
  a61=(a61-a62);
  a62=(a34*a10);
  a48=(a35*a08);
  a19=(a50+a48);
  a52=(a52*a53);
  a19=(a19-a52);
  a52=(a34*a19);
  a08=(a34*a08);
  a53=(a56+a08);
  a53=(a53-a47);
  a59=(a35*a53);
  a52=(a52-a59);
  a59=(a62*a52);
  a61=(a61-a59);
  a61=(a17*a61);
  a53=(a34*a53);
  a59=(a35*a19);
  a59=(a53+a59);
  a59=(a18*a59);
  a25=(a25-a59);
  a59=(a00*a17);
  a62=(a59-a62);
  a25=(a25*a62);
  a61=(a61+a25);
  a19=(a35*a19);
  a53=(a53+a19);
  a19=(a18-a53);
  a15=(a15*a52);
  a25=(a41*a17);
  a15=(a15+a25);
  a25=(a00*a34);
  a25=(a25*a31);
  a15=(a15-a25);
  a19=(a19*a15);
  a61=(a61-a19);
  a19=(a35*a52);
  a15=(a00*a31);
  a10=(a10*a53);
  a15=(a15-a10);
  a19=(a19*a15);
  a61=(a61+a19);
  a19=(a01*a31);
  a53=(a35*a53);
  a52=(a34*a52);
  a53=(a53+a52);
  a19=(a19*a53);
  a61=(a61+a19);
  a31=(a34*a31);
  a31=(a31*a41);
  a61=(a61-a31);
  a27=(a27/a61);
  a27=(-a27);
  if (res[0]!=0) res[0][0]=a27;
  a16=(a16+a26);
  a16=(a16+a28);
  a11=(a11-a16);
  a11=(a11+a32);
  a32=(a07*a33);
  a11=(a11+a32);
  a33=(a29*a33);
  a11=(a11+a33);
  a33=(a36*a09);
  a32=(a42*a14);
  a16=(a33-a32);
  a28=(a50*a01);
  a26=(a44*a28);
  a16=(a16+a26);
  a26=(a00*a47);
  a27=(a44*a26);
  a16=(a16+a27);
  a27=(a38*a28);
  a16=(a16+a27);
  a26=(a38*a26);
  a16=(a16+a26);
  a26=(a01*a38);
  a27=(a48*a26);
  a16=(a16+a27);
  a27=(a54*a01);
  a31=(a44*a27);
  a16=(a16-a31);
  a31=(a56*a00);
  a41=(a44*a31);
  a16=(a16-a41);
  a41=(a54*a26);
  a16=(a16-a41);
  a31=(a38*a31);
  a16=(a16-a31);
  a31=(a44*a00);
  a41=(a08*a31);
  a16=(a16-a41);
  a16=(a11*a16);
  a41=(a02*a06);
  a19=(a01*a12);
  a53=(a38*a19);
  a52=(a50*a53);
  a19=(a44*a19);
  a15=(a50*a19);
  a52=(a52+a15);
  a15=(a00*a05);
  a10=(a38*a15);
  a25=(a50*a10);
  a52=(a52+a25);
  a15=(a44*a15);
  a25=(a50*a15);
  a52=(a52+a25);
  a33=(a12*a33);
  a52=(a52+a33);
  a33=(a48*a53);
  a52=(a52+a33);
  a48=(a48*a10);
  a52=(a52+a48);
  a48=(a54*a53);
  a52=(a52-a48);
  a48=(a54*a19);
  a52=(a52-a48);
  a48=(a54*a10);
  a52=(a52-a48);
  a48=(a54*a15);
  a52=(a52-a48);
  a36=(a36*a05);
  a36=(a36*a14);
  a52=(a52+a36);
  a41=(a41*a52);
  a16=(a16+a41);
  a41=(a03*a06);
  a52=(a56*a53);
  a36=(a56*a19);
  a52=(a52+a36);
  a36=(a56*a10);
  a52=(a52+a36);
  a36=(a56*a15);
  a52=(a52+a36);
  a05=(a05*a32);
  a52=(a52+a05);
  a05=(a08*a19);
  a52=(a52+a05);
  a08=(a08*a15);
  a52=(a52+a08);
  a08=(a47*a53);
  a52=(a52-a08);
  a08=(a47*a19);
  a52=(a52-a08);
  a08=(a47*a10);
  a52=(a52-a08);
  a08=(a47*a15);
  a52=(a52-a08);
  a42=(a42*a12);
  a42=(a42*a09);
  a52=(a52+a42);
  a41=(a41*a52);
  a16=(a16+a41);
  a06=(a20*a06);
  a53=(a53+a19);
  a53=(a53+a10);
  a53=(a53+a15);
  a06=(a06*a53);
  a16=(a16+a06);
  a16=(a16/a61);
  if (res[0]!=0) res[0][1]=a16;
  a16=(a34*a23);
  a06=(a16*a29);
  a53=(a56*a06);
  a23=(a35*a23);
  a15=(a07*a23);
  a10=(a15*a54);
  a53=(a53+a10);
  a23=(a29*a23);
  a10=(a23*a50);
  a53=(a53+a10);
  a10=(a00*a39);
  a19=(a10*a24);
  a53=(a53+a19);
  a31=(a30*a31);
  a19=(a31*a24);
  a53=(a53+a19);
  a19=(a35*a18);
  a41=(a27*a19);
  a52=(a41*a13);
  a53=(a53+a52);
  a52=(a34*a59);
  a42=(a56*a52);
  a09=(a42*a24);
  a53=(a53+a09);
  a09=(a01*a34);
  a12=(a49*a09);
  a08=(a12*a13);
  a53=(a53+a08);
  a59=(a35*a59);
  a08=(a59*a50);
  a05=(a08*a24);
  a53=(a53+a05);
  a38=(a21*a38);
  a05=(a00*a29);
  a32=(a38*a05);
  a53=(a53+a32);
  a16=(a16*a07);
  a32=(a16*a47);
  a53=(a53+a32);
  a05=(a05*a45);
  a53=(a53+a05);
  a05=(a56*a16);
  a53=(a53-a05);
  a05=(a15*a50);
  a53=(a53-a05);
  a05=(a23*a54);
  a53=(a53-a05);
  a21=(a21*a26);
  a26=(a21*a13);
  a53=(a53-a26);
  a26=(a01*a45);
  a05=(a26*a13);
  a53=(a53-a05);
  a05=(a57*a09);
  a32=(a05*a13);
  a53=(a53-a32);
  a32=(a59*a54);
  a36=(a32*a24);
  a53=(a53-a36);
  a36=(a28*a19);
  a14=(a36*a13);
  a53=(a53-a14);
  a14=(a47*a52);
  a48=(a14*a24);
  a53=(a53-a48);
  a00=(a00*a07);
  a38=(a38*a00);
  a53=(a53-a38);
  a00=(a00*a45);
  a53=(a53-a00);
  a00=(a06*a47);
  a53=(a53-a00);
  a53=(a02*a53);
  a00=(a17*a09);
  a45=(a24*a00);
  a38=(a56*a45);
  a48=(a21*a29);
  a38=(a38+a48);
  a48=(a26*a29);
  a38=(a38+a48);
  a48=(a05*a29);
  a38=(a38+a48);
  a48=(a32*a07);
  a38=(a38+a48);
  a48=(a36*a29);
  a38=(a38+a48);
  a48=(a14*a07);
  a38=(a38+a48);
  a48=(a01*a13);
  a33=(a35*a48);
  a25=(a33*a55);
  a38=(a38+a25);
  a44=(a44*a30);
  a30=(a01*a24);
  a25=(a44*a30);
  a38=(a38+a25);
  a30=(a30*a39);
  a38=(a38+a30);
  a35=(a35*a01);
  a30=(a35*a24);
  a25=(a30*a51);
  a38=(a38+a25);
  a00=(a13*a00);
  a25=(a47*a00);
  a38=(a38+a25);
  a25=(a56*a00);
  a38=(a38-a25);
  a25=(a45*a47);
  a38=(a38-a25);
  a25=(a10*a07);
  a38=(a38-a25);
  a25=(a31*a07);
  a38=(a38-a25);
  a25=(a41*a29);
  a38=(a38-a25);
  a25=(a42*a07);
  a38=(a38-a25);
  a25=(a12*a29);
  a38=(a38-a25);
  a25=(a08*a07);
  a38=(a38-a25);
  a25=(a33*a51);
  a38=(a38-a25);
  a44=(a44*a48);
  a38=(a38-a44);
  a44=(a30*a55);
  a38=(a38-a44);
  a39=(a39*a48);
  a38=(a38-a39);
  a38=(a03*a38);
  a53=(a53+a38);
  a10=(a10+a31);
  a10=(a10+a41);
  a10=(a10+a42);
  a10=(a10+a12);
  a10=(a10+a08);
  a10=(a10-a21);
  a10=(a10-a26);
  a10=(a10-a05);
  a10=(a10-a32);
  a10=(a10-a36);
  a10=(a10-a14);
  a10=(a11*a10);
  a53=(a53+a10);
  a00=(a15+a00);
  a10=(a07*a52);
  a00=(a00+a10);
  a00=(a00-a45);
  a45=(a59*a24);
  a00=(a00-a45);
  a00=(a00-a23);
  a48=(a19*a48);
  a00=(a00+a48);
  a48=(a18*a09);
  a14=(a48*a29);
  a00=(a00-a14);
  a00=(a20*a00);
  a53=(a53-a00);
  a53=(a53/a61);
  if (res[0]!=0) res[0][2]=a53;
  a53=(a56*a45);
  a00=(a56*a23);
  a53=(a53+a00);
  a00=(a15*a47);
  a53=(a53+a00);
  a00=(a16*a50);
  a53=(a53+a00);
  a00=(a06*a54);
  a53=(a53+a00);
  a00=(a33*a49);
  a53=(a53+a00);
  a00=(a54*a52);
  a14=(a00*a24);
  a53=(a53+a14);
  a18=(a18*a34);
  a28=(a18*a28);
  a34=(a28*a13);
  a53=(a53+a34);
  a15=(a56*a15);
  a53=(a53-a15);
  a45=(a45*a47);
  a53=(a53-a45);
  a23=(a23*a47);
  a53=(a53-a23);
  a23=(a16*a54);
  a53=(a53-a23);
  a23=(a06*a50);
  a53=(a53-a23);
  a23=(a33*a57);
  a53=(a53-a23);
  a18=(a18*a27);
  a27=(a18*a13);
  a53=(a53-a27);
  a27=(a50*a52);
  a23=(a27*a24);
  a53=(a53-a23);
  a02=(a02*a53);
  a30=(a30*a17);
  a53=(a56*a30);
  a33=(a33*a17);
  a17=(a33*a47);
  a53=(a53+a17);
  a17=(a18*a29);
  a53=(a53+a17);
  a57=(a35*a57);
  a17=(a57*a29);
  a53=(a53+a17);
  a17=(a59*a47);
  a23=(a17*a07);
  a53=(a53+a23);
  a23=(a13*a09);
  a45=(a23*a51);
  a53=(a53+a45);
  a09=(a24*a09);
  a45=(a09*a55);
  a53=(a53+a45);
  a50=(a50*a10);
  a53=(a53+a50);
  a50=(a56*a33);
  a53=(a53-a50);
  a47=(a30*a47);
  a53=(a53-a47);
  a56=(a56*a59);
  a47=(a56*a07);
  a53=(a53-a47);
  a47=(a28*a29);
  a53=(a53-a47);
  a35=(a35*a49);
  a49=(a35*a29);
  a53=(a53-a49);
  a23=(a23*a55);
  a53=(a53-a23);
  a09=(a09*a51);
  a53=(a53-a09);
  a54=(a54*a10);
  a53=(a53-a54);
  a03=(a03*a53);
  a02=(a02+a03);
  a00=(a00+a56);
  a00=(a00+a28);
  a00=(a00+a35);
  a00=(a00-a18);
  a00=(a00-a57);
  a00=(a00-a27);
  a00=(a00-a17);
  a11=(a11*a00);
  a02=(a02+a11);
  a06=(a06+a33);
  a06=(a06-a16);
  a06=(a06-a30);
  a59=(a59*a07);
  a06=(a06+a59);
  a24=(a24*a52);
  a06=(a06+a24);
  a48=(a48*a13);
  a06=(a06-a48);
  a01=(a01*a29);
  a01=(a01*a19);
  a06=(a06-a01);
  a20=(a20*a06);
  a02=(a02-a20);
  a02=(a02/a61);
  if (res[1]!=0) res[1][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pressed_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pressed_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pressed_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void pressed_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pressed_C_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int pressed_C_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real pressed_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "loads";
    case 4: return "M_k";
    case 5: return "T";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pressed_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T_pressed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pressed_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pressed_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pressed_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* equilibrium:(geom[7],theta[2],angles[3],lam,loads[3],M_k)->(M[24],b[4]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25;
  a00=arg[2]? arg[2][0] : 0;
  a01=sin(a00);
  a02=(-a01);
  if (res[0]!=0) res[0][0]=a02;
  a00=cos(a00);
  if (res[0]!=0) res[0][1]=a00;
  a03=arg[3]? arg[3][0] : 0;
  a04=arg[0]? arg[0][4] : 0;
  a03=(a03*a04);
  a04=(a00*a03);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[1]? arg[1][0] : 0;
  a07=sin(a06);
  a07=(a05*a07);
  a04=(a04+a07);
  a07=(a01*a04);
  a08=cos(a06);
  a05=(a05*a08);
  a08=(a01*a03);
  a08=(a05-a08);
  a09=(a00*a08);
  a07=(a07+a09);
  a07=(-a07);
  if (res[0]!=0) res[0][2]=a07;
  a07=0.;
  if (res[0]!=0) res[0][3]=a07;
  a09=arg[2]? arg[2][1] : 0;
  a10=sin(a09);
  a11=(-a10);
  if (res[0]!=0) res[0][4]=a11;
  a09=cos(a09);
  if (res[0]!=0) res[0][5]=a09;
  a12=(a03*a09);
  a13=arg[0]? arg[0][1] : 0;
  a14=arg[0]? arg[0][5] : 0;
  a06=(a06+a14);
  a14=sin(a06);
  a14=(a13*a14);
  a12=(a12+a14);
  a14=(a12*a10);
  a06=cos(a06);
  a13=(a13*a06);
  a06=(a03*a10);
  a06=(a13-a06);
  a15=(a06*a09);
  a14=(a14+a15);
  a14=(-a14);
  if (res[0]!=0) res[0][6]=a14;
  if (res[0]!=0) res[0][7]=a07;
  a14=arg[2]? arg[2][2] : 0;
  a15=sin(a14);
  a16=(-a15);
  if (res[0]!=0) res[0][8]=a16;
  a14=cos(a14);
  if (res[0]!=0) res[0][9]=a14;
  if (res[0]!=0) res[0][10]=a07;
  a17=arg[1]? arg[1][1] : 0;
  a18=cos(a17);
  a19=arg[0]? arg[0][3] : 0;
  a20=(a18*a19);
  a21=arg[0]? arg[0][2] : 0;
  a22=arg[0]? arg[0][6] : 0;
  a22=(a17+a22);
  a23=cos(a22);
  a23=(a21*a23);
  a24=(a20-a23);
  a25=(a15*a03);
  a24=(a24+a25);
  a25=(a14*a24);
  a03=(a14*a03);
  a22=sin(a22);
  a21=(a21*a22);
  a03=(a03+a21);
  a17=sin(a17);
  a17=(a19*a17);
  a03=(a03-a17);
  a17=(a15*a03);
  a25=(a25-a17);
  if (res[0]!=0) res[0][11]=a25;
  a25=(-a00);
  if (res[0]!=0) res[0][12]=a25;
  if (res[0]!=0) res[0][13]=a02;
  a01=(a01*a08);
  a00=(a00*a04);
  a01=(a01-a00);
  if (res[0]!=0) res[0][14]=a01;
  if (res[0]!=0) res[0][15]=a07;
  a01=(-a09);
  if (res[0]!=0) res[0][16]=a01;
  if (res[0]!=0) res[0][17]=a11;
  a06=(a06*a10);
  a12=(a12*a09);
  a06=(a06-a12);
  if (res[0]!=0) res[0][18]=a06;
  if (res[0]!=0) res[0][19]=a07;
  a06=(-a14);
  if (res[0]!=0) res[0][20]=a06;
  if (res[0]!=0) res[0][21]=a16;
  if (res[0]!=0) res[0][22]=a07;
  a15=(a15*a24);
  a14=(a14*a03);
  a15=(a15+a14);
  a15=(-a15);
  if (res[0]!=0) res[0][23]=a15;
  if (res[1]!=0) res[1][0]=a07;
  a07=arg[4]? arg[4][0] : 0;
  a15=3.;
  a14=arg[4]? arg[4][1] : 0;
  a15=(a15*a14);
  a15=(a07+a15);
  if (res[1]!=0) res[1][1]=a15;
  a15=arg[5]? arg[5][0] : 0;
  a13=(a13*a14);
  a13=(a15-a13);
  a05=(a05*a14);
  a13=(a13-a05);
  if (res[1]!=0) res[1][2]=a13;
  a18=(a18*a07);
  a18=(a18*a19);
  a19=arg[4]? arg[4][2] : 0;
  a07=(a07*a19);
  a15=(a15+a07);
  a23=(a23-a20);
  a14=(a14*a23);
  a15=(a15+a14);
  a18=(a18-a15);
  if (res[1]!=0) res[1][3]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int equilibrium(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int equilibrium_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void equilibrium_release(int mem) {
}

CASADI_SYMBOL_EXPORT void equilibrium_incref(void) {
}

CASADI_SYMBOL_EXPORT void equilibrium_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int equilibrium_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int equilibrium_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real equilibrium_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* equilibrium_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "angles";
    case 3: return "lam";
    case 4: return "loads";
    case 5: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* equilibrium_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M";
    case 1: return "b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* equilibrium_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s4;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s1;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* equilibrium_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int equilibrium_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int equilibrium_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* spring_moment:(spring[3],dpsi)->(M_k) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4;
  a0=0.;
  a1=arg[0]? arg[0][2] : 0;
  a1=(a0<a1);
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][0] : 0;
  a4=arg[0]? arg[0][1] : 0;
  a3=(a3*a4);
  a2=(a2+a3);
  a0=casadi_fmax(a0,a2);
  a0=(a1?a0:0);
  a1=(!a1);
  a1=(a1?a2:0);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int spring_moment(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int spring_moment_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void spring_moment_release(int mem) {
}

CASADI_SYMBOL_EXPORT void spring_moment_incref(void) {
}

CASADI_SYMBOL_EXPORT void spring_moment_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int spring_moment_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int spring_moment_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real spring_moment_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* spring_moment_name_in(casadi_int i) {
  switch (i) {
    case 0: return "spring";
    case 1: return "dpsi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* spring_moment_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* spring_moment_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* spring_moment_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int spring_moment_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int spring_moment_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* h_max:(geom[7])->(h_max) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3;
  a0=arg[0]? arg[0][0] : 0;
  a1=casadi_sq(a0);
  a2=arg[0]? arg[0][1] : 0;
  a3=casadi_sq(a2);
  a1=(a1+a3);
  a3=arg[0]? arg[0][4] : 0;
  a3=casadi_sq(a3);
  a1=(a1-a3);
  a3=-2.;
  a3=(a3*a0);
  a3=(a3*a2);
  a2=arg[0]? arg[0][5] : 0;
  a2=cos(a2);
  a3=(a3*a2);
  a1=(a1+a3);
  a1=sqrt(a1);
  if (res[0]!=0) res[0][0]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int h_max(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int h_max_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void h_max_release(int mem) {
}

CASADI_SYMBOL_EXPORT void h_max_incref(void) {
}

CASADI_SYMBOL_EXPORT void h_max_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int h_max_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int h_max_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real h_max_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* h_max_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* h_max_name_out(casadi_int i) {
  switch (i) {
    case 0: return "h_max";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* h_max_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* h_max_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int h_max_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int h_max_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_pose:(geom[7],h[6],alpha[6],y[4])->(theta[4],s[4],pitch,roll,centres[18],contacts[18],E[6],D[6]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a03=(a01*a02);
  a03=(-a03);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a00);
  a05=(a02*a05);
  a05=(a04-a05);
  a03=atan2(a03,a05);
  a06=arg[1]? arg[1][0] : 0;
  a07=arg[1]? arg[1][1] : 0;
  a08=(a06-a07);
  a09=arg[0]? arg[0][4] : 0;
  a10=arg[2]? arg[2][0] : 0;
  a11=cos(a10);
  a12=arg[2]? arg[2][1] : 0;
  a13=cos(a12);
  a14=(a11-a13);
  a14=(a09*a14);
  a08=(a08+a14);
  a05=casadi_sq(a05);
  a01=casadi_sq(a01);
  a14=casadi_sq(a02);
  a01=(a01*a14);
  a05=(a05+a01);
  a05=sqrt(a05);
  a08=(a08/a05);
  a01=asin(a08);
  a01=(a03+a01);
  a14=(-a01);
  if (res[0]!=0) res[0][0]=a14;
  a14=3.1415926535897931e+00;
  a15=arg[0]? arg[0][6] : 0;
  a16=sin(a15);
  a17=arg[0]? arg[0][3] : 0;
  a18=(a16*a17);
  a19=arg[0]? arg[0][2] : 0;
  a20=cos(a15);
  a20=(a17*a20);
  a20=(a19-a20);
  a18=atan2(a18,a20);
  a21=(a01-a00);
  a22=sin(a21);
  a22=(a02*a22);
  a07=(a22-a07);
  a23=arg[1]? arg[1][2] : 0;
  a07=(a07+a23);
  a23=arg[2]? arg[2][2] : 0;
  a24=cos(a23);
  a25=(a13-a24);
  a25=(a09*a25);
  a07=(a07-a25);
  a20=casadi_sq(a20);
  a16=casadi_sq(a16);
  a25=casadi_sq(a17);
  a16=(a16*a25);
  a20=(a20+a16);
  a20=sqrt(a20);
  a07=(a07/a20);
  a16=asin(a07);
  a16=(a18-a16);
  a25=(a16+a15);
  a26=(a14-a25);
  if (res[0]!=0) res[0][1]=a26;
  a26=arg[1]? arg[1][3] : 0;
  a27=arg[1]? arg[1][4] : 0;
  a28=(a26-a27);
  a29=arg[2]? arg[2][3] : 0;
  a30=cos(a29);
  a31=arg[2]? arg[2][4] : 0;
  a32=cos(a31);
  a33=(a30-a32);
  a33=(a09*a33);
  a28=(a28+a33);
  a28=(a28/a05);
  a05=asin(a28);
  a05=(a03+a05);
  a33=(-a05);
  if (res[0]!=0) res[0][2]=a33;
  a33=(a05-a00);
  a34=sin(a33);
  a34=(a02*a34);
  a27=(a34-a27);
  a35=arg[1]? arg[1][5] : 0;
  a27=(a27+a35);
  a35=arg[2]? arg[2][5] : 0;
  a36=cos(a35);
  a37=(a32-a36);
  a37=(a09*a37);
  a27=(a27-a37);
  a27=(a27/a20);
  a37=asin(a27);
  a37=(a18-a37);
  a38=(a37+a15);
  a14=(a14-a38);
  if (res[0]!=0) res[0][3]=a14;
  a08=(-a08);
  if (res[1]!=0) res[1][0]=a08;
  a08=(-a07);
  if (res[1]!=0) res[1][1]=a08;
  a28=(-a28);
  if (res[1]!=0) res[1][2]=a28;
  a28=(-a27);
  if (res[1]!=0) res[1][3]=a28;
  a28=-5.0000000000000000e-01;
  a07=asin(a07);
  a08=(a28*a07);
  a20=(a02/a20);
  a00=(a00-a03);
  a00=sin(a00);
  a20=(a20*a00);
  a20=asin(a20);
  a08=(a08-a20);
  a27=asin(a27);
  a28=(a28*a27);
  a08=(a08+a28);
  if (res[2]!=0) res[2][0]=a08;
  a08=5.0000000000000000e-01;
  a28=arg[3]? arg[3][3] : 0;
  a08=(a08/a28);
  a30=(a30*a09);
  a20=(a26+a30);
  a00=sin(a05);
  a00=(a04*a00);
  a03=(a20-a00);
  a14=sin(a01);
  a14=(a04*a14);
  a11=(a11*a09);
  a39=(a14-a11);
  a39=(a39-a06);
  a40=sin(a25);
  a40=(a17*a40);
  a39=(a39-a40);
  a40=(a03+a39);
  a41=sin(a38);
  a41=(a41*a17);
  a40=(a40+a41);
  a08=(a08*a40);
  a08=asin(a08);
  a08=(-a08);
  if (res[3]!=0) res[3][0]=a08;
  a01=cos(a01);
  a01=(a01*a04);
  a15=(a18+a15);
  a08=(a15-a07);
  a40=cos(a08);
  a40=(a17*a40);
  a42=(a01-a40);
  if (res[4]!=0) res[4][0]=a42;
  a42=arg[3]? arg[3][0] : 0;
  if (res[4]!=0) res[4][1]=a42;
  a11=(a11+a06);
  if (res[4]!=0) res[4][2]=a11;
  a21=cos(a21);
  a21=(a21*a02);
  a43=(a21-a40);
  if (res[4]!=0) res[4][3]=a43;
  a43=arg[3]? arg[3][1] : 0;
  if (res[4]!=0) res[4][4]=a43;
  a11=(a11-a14);
  a22=(a22+a11);
  if (res[4]!=0) res[4][5]=a22;
  a07=(a07-a18);
  a14=cos(a07);
  a14=(a19*a14);
  a14=(-a14);
  if (res[4]!=0) res[4][6]=a14;
  a14=arg[3]? arg[3][2] : 0;
  if (res[4]!=0) res[4][7]=a14;
  a08=sin(a08);
  a08=(a17*a08);
  a08=(a11+a08);
  a07=sin(a07);
  a07=(a19*a07);
  a07=(a08+a07);
  if (res[4]!=0) res[4][8]=a07;
  a05=cos(a05);
  a05=(a05*a04);
  a15=(a15-a27);
  a04=cos(a15);
  a04=(a17*a04);
  a07=(a05-a04);
  if (res[4]!=0) res[4][9]=a07;
  a07=(-a42);
  if (res[4]!=0) res[4][10]=a07;
  if (res[4]!=0) res[4][11]=a20;
  a33=cos(a33);
  a33=(a33*a02);
  a02=(a33-a04);
  if (res[4]!=0) res[4][12]=a02;
  a02=(-a43);
  if (res[4]!=0) res[4][13]=a02;
  a34=(a34+a03);
  if (res[4]!=0) res[4][14]=a34;
  a27=(a27-a18);
  a18=cos(a27);
  a18=(a19*a18);
  a18=(-a18);
  if (res[4]!=0) res[4][15]=a18;
  a18=(-a14);
  if (res[4]!=0) res[4][16]=a18;
  a15=sin(a15);
  a15=(a17*a15);
  a15=(a03+a15);
  a27=sin(a27);
  a27=(a19*a27);
  a27=(a15+a27);
  if (res[4]!=0) res[4][17]=a27;
  a25=cos(a25);
  a25=(a17*a25);
  a01=(a01-a25);
  a10=sin(a10);
  a10=(a09*a10);
  a01=(a01-a10);
  if (res[5]!=0) res[5][0]=a01;
  if (res[5]!=0) res[5][1]=a42;
  if (res[5]!=0) res[5][2]=a06;
  a21=(a21-a25);
  a12=sin(a12);
  a12=(a09*a12);
  a21=(a21-a12);
  if (res[5]!=0) res[5][3]=a21;
  if (res[5]!=0) res[5][4]=a43;
  a13=(a13*a09);
  a22=(a22-a13);
  if (res[5]!=0) res[5][5]=a22;
  a22=cos(a16);
  a22=(a19*a22);
  a23=sin(a23);
  a23=(a09*a23);
  a22=(a22+a23);
  a22=(-a22);
  if (res[5]!=0) res[5][6]=a22;
  if (res[5]!=0) res[5][7]=a14;
  a24=(a24*a09);
  a39=(a39+a24);
  a16=sin(a16);
  a16=(a19*a16);
  a39=(a39+a16);
  a39=(-a39);
  if (res[5]!=0) res[5][8]=a39;
  a38=cos(a38);
  a17=(a17*a38);
  a05=(a05-a17);
  a29=sin(a29);
  a29=(a09*a29);
  a05=(a05-a29);
  if (res[5]!=0) res[5][9]=a05;
  if (res[5]!=0) res[5][10]=a07;
  if (res[5]!=0) res[5][11]=a26;
  a33=(a33-a17);
  a31=sin(a31);
  a31=(a09*a31);
  a33=(a33-a31);
  if (res[5]!=0) res[5][12]=a33;
  if (res[5]!=0) res[5][13]=a02;
  a32=(a32*a09);
  a34=(a34-a32);
  if (res[5]!=0) res[5][14]=a34;
  a34=cos(a37);
  a34=(a19*a34);
  a35=sin(a35);
  a35=(a09*a35);
  a34=(a34+a35);
  a34=(-a34);
  if (res[5]!=0) res[5][15]=a34;
  if (res[5]!=0) res[5][16]=a18;
  a26=(a26-a00);
  a26=(a26+a30);
  a26=(a26+a41);
  a36=(a36*a09);
  a26=(a26-a36);
  a37=sin(a37);
  a19=(a19*a37);
  a26=(a26-a19);
  if (res[5]!=0) res[5][17]=a26;
  a40=(-a40);
  if (res[6]!=0) res[6][0]=a40;
  if (res[6]!=0) res[6][1]=a28;
  if (res[6]!=0) res[6][2]=a11;
  a04=(-a04);
  if (res[6]!=0) res[6][3]=a04;
  a04=(-a28);
  if (res[6]!=0) res[6][4]=a04;
  if (res[6]!=0) res[6][5]=a03;
  a03=0.;
  if (res[7]!=0) res[7][0]=a03;
  if (res[7]!=0) res[7][1]=a28;
  if (res[7]!=0) res[7][2]=a08;
  if (res[7]!=0) res[7][3]=a03;
  if (res[7]!=0) res[7][4]=a04;
  if (res[7]!=0) res[7][5]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_pose_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_pose_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_pose_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_pose_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_pose_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int full_pose_n_out(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_real full_pose_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_pose_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "h";
    case 2: return "alpha";
    case 3: return "y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_pose_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "s";
    case 2: return "pitch";
    case 3: return "roll";
    case 4: return "centres";
    case 5: return "contacts";
    case 6: return "E";
    case 7: return "D";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_pose_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s7;
    case 2: return casadi_s7;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_pose_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s8;
    case 5: return casadi_s8;
    case 6: return casadi_s7;
    case 7: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_pose_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_pose_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_statics:(geom[7],theta[4],h[6],alpha[6],y[4],cg[3],u[3],e1[3],e2[3],loads[2],M_k[2])->(A[49],b[7]) */
static int casadi_f9(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55;
  a00=1.;
  if (res[0]!=0) res[0][0]=a00;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[6]? arg[6][1] : 0;
  a03=(a01*a02);
  a04=arg[6]? arg[6][2] : 0;
  a05=arg[4]? arg[4][0] : 0;
  a06=(a04*a05);
  a03=(a03-a06);
  a07=arg[7]? arg[7][0] : 0;
  a08=(a03*a07);
  a09=arg[6]? arg[6][0] : 0;
  a05=(a09*a05);
  a10=arg[0]? arg[0][3] : 0;
  a11=arg[1]? arg[1][1] : 0;
  a12=cos(a11);
  a12=(a10*a12);
  a13=arg[0]? arg[0][0] : 0;
  a14=arg[1]? arg[1][0] : 0;
  a15=cos(a14);
  a15=(a13*a15);
  a16=arg[0]? arg[0][4] : 0;
  a17=arg[3]? arg[3][0] : 0;
  a18=sin(a17);
  a18=(a16*a18);
  a18=(a15-a18);
  a19=(a12+a18);
  a20=(a19*a02);
  a20=(a05-a20);
  a21=arg[7]? arg[7][2] : 0;
  a22=(a20*a21);
  a08=(a08+a22);
  a22=(a01*a09);
  a19=(a19*a04);
  a22=(a22-a19);
  a23=arg[7]? arg[7][1] : 0;
  a24=(a22*a23);
  a08=(a08-a24);
  if (res[0]!=0) res[0][1]=a08;
  a08=arg[8]? arg[8][0] : 0;
  a03=(a03*a08);
  a24=arg[8]? arg[8][2] : 0;
  a20=(a20*a24);
  a03=(a03+a20);
  a20=arg[8]? arg[8][1] : 0;
  a22=(a22*a20);
  a03=(a03-a22);
  if (res[0]!=0) res[0][2]=a03;
  a03=sin(a14);
  a03=(a13*a03);
  a17=cos(a17);
  a17=(a16*a17);
  a22=(a03+a17);
  a25=(a22*a09);
  a18=(a18*a04);
  a25=(a25+a18);
  if (res[0]!=0) res[0][3]=a25;
  a25=sin(a11);
  a25=(a10*a25);
  a18=(a22+a25);
  a26=(a18*a09);
  a19=(a19+a26);
  if (res[0]!=0) res[0][4]=a19;
  a19=0.;
  if (res[0]!=0) res[0][5]=a19;
  if (res[0]!=0) res[0][6]=a19;
  if (res[0]!=0) res[0][7]=a00;
  a26=arg[4]? arg[4][1] : 0;
  a27=(a09*a26);
  a28=arg[0]? arg[0][1] : 0;
  a29=arg[0]? arg[0][5] : 0;
  a14=(a14+a29);
  a30=cos(a14);
  a30=(a28*a30);
  a31=arg[3]? arg[3][1] : 0;
  a32=sin(a31);
  a32=(a16*a32);
  a32=(a30-a32);
  a33=(a32+a12);
  a34=(a33*a02);
  a34=(a27-a34);
  a35=(a34*a21);
  a22=(a22+a01);
  a14=sin(a14);
  a14=(a28*a14);
  a22=(a22-a14);
  a31=cos(a31);
  a31=(a16*a31);
  a36=(a22-a31);
  a37=(a36*a02);
  a26=(a04*a26);
  a37=(a37-a26);
  a38=(a37*a07);
  a35=(a35+a38);
  a36=(a36*a09);
  a33=(a33*a04);
  a36=(a36-a33);
  a38=(a36*a23);
  a35=(a35-a38);
  if (res[0]!=0) res[0][8]=a35;
  a34=(a34*a24);
  a37=(a37*a08);
  a34=(a34+a37);
  a36=(a36*a20);
  a34=(a34-a36);
  if (res[0]!=0) res[0][9]=a34;
  a32=(a32*a04);
  a31=(a31+a14);
  a34=(a31*a09);
  a32=(a32+a34);
  if (res[0]!=0) res[0][10]=a32;
  a31=(a25+a31);
  a31=(a09*a31);
  a33=(a33+a31);
  if (res[0]!=0) res[0][11]=a33;
  if (res[0]!=0) res[0][12]=a19;
  if (res[0]!=0) res[0][13]=a19;
  if (res[0]!=0) res[0][14]=a00;
  a33=arg[4]? arg[4][2] : 0;
  a31=(a09*a33);
  a32=arg[0]? arg[0][6] : 0;
  a34=(a11+a32);
  a36=cos(a34);
  a37=arg[0]? arg[0][2] : 0;
  a35=(a36*a37);
  a38=arg[3]? arg[3][2] : 0;
  a39=sin(a38);
  a39=(a16*a39);
  a39=(a35-a39);
  a40=(a39*a02);
  a40=(a31-a40);
  a41=(a40*a21);
  a18=(a18+a01);
  a34=sin(a34);
  a34=(a37*a34);
  a42=(a18-a34);
  a38=cos(a38);
  a38=(a16*a38);
  a43=(a42-a38);
  a44=(a43*a02);
  a33=(a04*a33);
  a44=(a44-a33);
  a45=(a44*a07);
  a41=(a41+a45);
  a43=(a43*a09);
  a39=(a39*a04);
  a43=(a43-a39);
  a45=(a43*a23);
  a41=(a41-a45);
  if (res[0]!=0) res[0][15]=a41;
  a40=(a40*a24);
  a44=(a44*a08);
  a40=(a40+a44);
  a43=(a43*a20);
  a40=(a40-a43);
  if (res[0]!=0) res[0][16]=a40;
  if (res[0]!=0) res[0][17]=a19;
  a38=(a38+a34);
  a38=(a09*a38);
  a39=(a39+a38);
  if (res[0]!=0) res[0][18]=a39;
  if (res[0]!=0) res[0][19]=a19;
  if (res[0]!=0) res[0][20]=a19;
  if (res[0]!=0) res[0][21]=a00;
  a39=arg[2]? arg[2][3] : 0;
  a38=(a39*a02);
  a06=(a06+a38);
  a38=(a06*a07);
  a40=arg[1]? arg[1][3] : 0;
  a43=cos(a40);
  a43=(a10*a43);
  a44=arg[1]? arg[1][2] : 0;
  a41=cos(a44);
  a41=(a13*a41);
  a45=arg[3]? arg[3][3] : 0;
  a46=sin(a45);
  a46=(a16*a46);
  a46=(a41-a46);
  a47=(a43+a46);
  a48=(a47*a02);
  a05=(a05+a48);
  a48=(a05*a21);
  a38=(a38-a48);
  a48=(a39*a09);
  a47=(a47*a04);
  a48=(a48-a47);
  a49=(a48*a23);
  a38=(a38-a49);
  if (res[0]!=0) res[0][22]=a38;
  a06=(a06*a08);
  a05=(a05*a24);
  a06=(a06-a05);
  a48=(a48*a20);
  a06=(a06-a48);
  if (res[0]!=0) res[0][23]=a06;
  if (res[0]!=0) res[0][24]=a19;
  if (res[0]!=0) res[0][25]=a19;
  a46=(a46*a04);
  a06=sin(a44);
  a06=(a13*a06);
  a45=cos(a45);
  a45=(a16*a45);
  a48=(a06+a45);
  a05=(a48*a09);
  a46=(a46+a05);
  if (res[0]!=0) res[0][26]=a46;
  a46=sin(a40);
  a46=(a10*a46);
  a05=(a48+a46);
  a38=(a05*a09);
  a47=(a47+a38);
  if (res[0]!=0) res[0][27]=a47;
  if (res[0]!=0) res[0][28]=a00;
  a48=(a48+a39);
  a44=(a44+a29);
  a47=sin(a44);
  a47=(a28*a47);
  a48=(a48-a47);
  a38=arg[3]? arg[3][4] : 0;
  a49=cos(a38);
  a49=(a16*a49);
  a50=(a48-a49);
  a51=(a50*a02);
  a26=(a26+a51);
  a51=(a26*a07);
  a44=cos(a44);
  a44=(a28*a44);
  a38=sin(a38);
  a38=(a16*a38);
  a38=(a44-a38);
  a52=(a43+a38);
  a53=(a52*a02);
  a27=(a27+a53);
  a53=(a27*a21);
  a51=(a51-a53);
  a50=(a50*a09);
  a52=(a52*a04);
  a50=(a50-a52);
  a53=(a50*a23);
  a51=(a51-a53);
  if (res[0]!=0) res[0][29]=a51;
  a26=(a26*a08);
  a27=(a27*a24);
  a26=(a26-a27);
  a50=(a50*a20);
  a26=(a26-a50);
  if (res[0]!=0) res[0][30]=a26;
  if (res[0]!=0) res[0][31]=a19;
  if (res[0]!=0) res[0][32]=a19;
  a38=(a38*a04);
  a49=(a49+a47);
  a26=(a49*a09);
  a38=(a38+a26);
  if (res[0]!=0) res[0][33]=a38;
  a49=(a46+a49);
  a49=(a09*a49);
  a52=(a52+a49);
  if (res[0]!=0) res[0][34]=a52;
  if (res[0]!=0) res[0][35]=a00;
  a05=(a05+a39);
  a52=(a40+a32);
  a49=sin(a52);
  a49=(a37*a49);
  a38=(a05-a49);
  a26=arg[3]? arg[3][5] : 0;
  a50=cos(a26);
  a50=(a16*a50);
  a27=(a38-a50);
  a51=(a27*a02);
  a33=(a33+a51);
  a51=(a33*a07);
  a52=cos(a52);
  a53=(a52*a37);
  a26=sin(a26);
  a16=(a16*a26);
  a16=(a53-a16);
  a26=(a16*a02);
  a31=(a31+a26);
  a26=(a31*a21);
  a51=(a51-a26);
  a27=(a27*a09);
  a16=(a16*a04);
  a27=(a27-a16);
  a26=(a27*a23);
  a51=(a51-a26);
  if (res[0]!=0) res[0][36]=a51;
  a33=(a33*a08);
  a31=(a31*a24);
  a33=(a33-a31);
  a27=(a27*a20);
  a33=(a33-a27);
  if (res[0]!=0) res[0][37]=a33;
  if (res[0]!=0) res[0][38]=a19;
  if (res[0]!=0) res[0][39]=a19;
  if (res[0]!=0) res[0][40]=a19;
  a50=(a50+a49);
  a50=(a09*a50);
  a16=(a16+a50);
  if (res[0]!=0) res[0][41]=a16;
  if (res[0]!=0) res[0][42]=a19;
  if (res[0]!=0) res[0][43]=a19;
  if (res[0]!=0) res[0][44]=a19;
  if (res[0]!=0) res[0][45]=a19;
  if (res[0]!=0) res[0][46]=a00;
  if (res[0]!=0) res[0][47]=a19;
  if (res[0]!=0) res[0][48]=a00;
  a19=arg[9]? arg[9][0] : 0;
  a16=6.;
  a50=arg[9]? arg[9][1] : 0;
  a16=(a16*a50);
  a16=(a19+a16);
  if (res[1]!=0) res[1][0]=a16;
  a16=5.0000000000000000e-01;
  a33=(a12+a15);
  a27=(2.*a33);
  a27=(a27*a50);
  a27=(a27*a04);
  a17=(a17+a01);
  a01=(2.*a50);
  a31=(a01*a09);
  a51=(a17*a31);
  a26=(a45+a39);
  a54=(a31*a26);
  a51=(a51+a54);
  a54=(a31*a22);
  a51=(a51+a54);
  a54=(a31*a42);
  a51=(a51+a54);
  a54=(a31*a48);
  a51=(a51+a54);
  a31=(a31*a38);
  a51=(a51+a31);
  a05=(a18+a05);
  a11=(a16*a11);
  a11=(a32+a11);
  a40=(a16*a40);
  a11=(a11+a40);
  a40=cos(a32);
  a40=(a10*a40);
  a40=(a37-a40);
  a31=casadi_sq(a40);
  a32=sin(a32);
  a54=casadi_sq(a32);
  a55=casadi_sq(a10);
  a54=(a54*a55);
  a31=(a31+a54);
  a31=sqrt(a31);
  a31=(a28/a31);
  a54=sin(a29);
  a54=(a28*a54);
  a54=(-a54);
  a55=cos(a29);
  a28=(a28*a55);
  a13=(a13-a28);
  a54=atan2(a54,a13);
  a29=(a29-a54);
  a29=sin(a29);
  a31=(a31*a29);
  a31=asin(a31);
  a11=(a11+a31);
  a32=(a32*a10);
  a32=atan2(a32,a40);
  a11=(a11+a32);
  a32=sin(a11);
  a40=arg[5]? arg[5][0] : 0;
  a10=(a32*a40);
  a31=-2.5000000000000000e-01;
  a18=(a18-a06);
  a18=(a18-a45);
  a18=(a18-a46);
  a18=(a18-a39);
  a39=casadi_sq(a18);
  a31=(a31*a39);
  a39=arg[4]? arg[4][3] : 0;
  a45=casadi_sq(a39);
  a31=(a31/a45);
  a00=(a00+a31);
  a00=sqrt(a00);
  a00=(2.*a00);
  a31=(a10*a00);
  a05=(a05+a31);
  a18=(a18/a39);
  a39=arg[5]? arg[5][1] : 0;
  a31=(a18*a39);
  a05=(a05+a31);
  a11=cos(a11);
  a31=arg[5]? arg[5][2] : 0;
  a45=(a11*a31);
  a29=(a00*a45);
  a05=(a05-a29);
  a05=(a19*a05);
  a29=(a05*a09);
  a51=(a51+a29);
  a29=(2.*a19);
  a11=(a11*a40);
  a32=(a32*a31);
  a11=(a11+a32);
  a29=(a29*a11);
  a11=(a29*a04);
  a51=(a51+a11);
  a27=(a27-a51);
  a51=(a43+a41);
  a11=(2.*a51);
  a11=(a11*a50);
  a11=(a11*a04);
  a27=(a27+a11);
  a12=(a30+a12);
  a11=(2.*a12);
  a11=(a11*a50);
  a11=(a11*a04);
  a27=(a27+a11);
  a43=(a43+a44);
  a11=(2.*a43);
  a11=(a11*a50);
  a11=(a11*a04);
  a27=(a27+a11);
  a36=(2.*a36);
  a36=(a36*a50);
  a36=(a36*a04);
  a36=(a36*a37);
  a27=(a27+a36);
  a52=(2.*a52);
  a52=(a52*a50);
  a52=(a52*a04);
  a52=(a52*a37);
  a27=(a27+a52);
  a52=(a16*a27);
  a52=(a52*a23);
  a01=(a01*a02);
  a17=(a17*a01);
  a26=(a26*a01);
  a17=(a17+a26);
  a05=(a05*a02);
  a17=(a17+a05);
  a22=(a22*a01);
  a17=(a17+a22);
  a42=(a42*a01);
  a17=(a17+a42);
  a48=(a48*a01);
  a17=(a17+a48);
  a38=(a38*a01);
  a17=(a17+a38);
  a00=(a00*a39);
  a45=(a18*a45);
  a00=(a00+a45);
  a10=(a10*a18);
  a00=(a00-a10);
  a19=(a19*a00);
  a00=(a19*a04);
  a17=(a17-a00);
  a00=(a16*a17);
  a00=(a00*a07);
  a52=(a52+a00);
  a00=-5.0000000000000000e-01;
  a07=(a35*a01);
  a10=(a53*a01);
  a07=(a07+a10);
  a10=(a01*a33);
  a07=(a07+a10);
  a10=(a01*a51);
  a07=(a07+a10);
  a10=(a01*a12);
  a07=(a07+a10);
  a01=(a01*a43);
  a07=(a07+a01);
  a19=(a19*a09);
  a07=(a07-a19);
  a29=(a29*a02);
  a07=(a07-a29);
  a29=(a00*a07);
  a29=(a29*a21);
  a52=(a52+a29);
  if (res[1]!=0) res[1][1]=a52;
  a27=(a16*a27);
  a27=(a27*a20);
  a16=(a16*a17);
  a16=(a16*a08);
  a27=(a27+a16);
  a00=(a00*a07);
  a00=(a00*a24);
  a27=(a27+a00);
  if (res[1]!=0) res[1][2]=a27;
  a27=arg[10]? arg[10][0] : 0;
  a00=(a50*a09);
  a24=(a03*a00);
  a27=(a27+a24);
  a24=(a00*a14);
  a27=(a27+a24);
  a24=(a50*a04);
  a30=(a24*a30);
  a27=(a27+a30);
  a15=(a24*a15);
  a27=(a27+a15);
  if (res[1]!=0) res[1][3]=a27;
  a35=(a35*a04);
  a34=(a34*a09);
  a35=(a35+a34);
  a33=(a33*a04);
  a35=(a35+a33);
  a12=(a12*a04);
  a35=(a35+a12);
  a03=(a03+a25);
  a03=(a09*a03);
  a35=(a35+a03);
  a25=(a25+a14);
  a25=(a09*a25);
  a35=(a35+a25);
  a35=(a50*a35);
  if (res[1]!=0) res[1][4]=a35;
  a35=arg[10]? arg[10][1] : 0;
  a25=(a00*a06);
  a35=(a35+a25);
  a00=(a00*a47);
  a35=(a35+a00);
  a41=(a24*a41);
  a35=(a35+a41);
  a24=(a24*a44);
  a35=(a35+a24);
  if (res[1]!=0) res[1][5]=a35;
  a53=(a53*a04);
  a49=(a49*a09);
  a53=(a53+a49);
  a51=(a51*a04);
  a53=(a53+a51);
  a43=(a43*a04);
  a53=(a53+a43);
  a06=(a06+a46);
  a06=(a09*a06);
  a53=(a53+a06);
  a46=(a46+a47);
  a09=(a09*a46);
  a53=(a53+a09);
  a50=(a50*a53);
  if (res[1]!=0) res[1][6]=a50;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_statics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f9(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_statics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_statics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_statics_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_statics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_statics_n_in(void) { return 11;}

CASADI_SYMBOL_EXPORT casadi_int full_statics_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real full_statics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_statics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "y";
    case 5: return "cg";
    case 6: return "u";
    case 7: return "e1";
    case 8: return "e2";
    case 9: return "loads";
    case 10: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_statics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "b";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_statics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    case 5: return casadi_s1;
    case 6: return casadi_s1;
    case 7: return casadi_s1;
    case 8: return casadi_s1;
    case 9: return casadi_s4;
    case 10: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_statics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_statics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 11;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_statics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 11*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_body:(geom[7],theta[4],h[6],alpha[6],y[4],cg[3],W_b,rho[2])->(cg_xy[2],P[2],tau) */
static int casadi_f10(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46;
  a00=arg[0]? arg[0][6] : 0;
  a01=5.0000000000000000e-01;
  a02=arg[1]? arg[1][1] : 0;
  a03=(a01*a02);
  a03=(a00+a03);
  a04=arg[1]? arg[1][3] : 0;
  a05=(a01*a04);
  a03=(a03+a05);
  a05=sin(a00);
  a06=arg[0]? arg[0][3] : 0;
  a07=(a05*a06);
  a08=arg[0]? arg[0][2] : 0;
  a00=cos(a00);
  a09=(a00*a06);
  a10=(a08-a09);
  a07=atan2(a07,a10);
  a03=(a03+a07);
  a07=arg[0]? arg[0][1] : 0;
  a11=arg[0]? arg[0][5] : 0;
  a12=sin(a11);
  a12=(a07*a12);
  a12=(-a12);
  a13=arg[0]? arg[0][0] : 0;
  a14=cos(a11);
  a14=(a07*a14);
  a14=(a13-a14);
  a12=atan2(a12,a14);
  a11=(a11-a12);
  a11=sin(a11);
  a07=(a07*a11);
  a11=casadi_sq(a06);
  a05=casadi_sq(a05);
  a05=(a11*a05);
  a10=casadi_sq(a10);
  a10=(a05+a10);
  a10=sqrt(a10);
  a10=(a07/a10);
  a10=asin(a10);
  a10=(a03+a10);
  a12=sin(a10);
  a14=arg[5]? arg[5][2] : 0;
  a15=(a12*a14);
  a10=cos(a10);
  a16=arg[5]? arg[5][0] : 0;
  a17=(a10*a16);
  a15=(a15+a17);
  a17=(-a15);
  if (res[0]!=0) res[0][0]=a17;
  a17=arg[5]? arg[5][1] : 0;
  a18=1.;
  a19=-2.5000000000000000e-01;
  a20=arg[4]? arg[4][3] : 0;
  a21=casadi_sq(a20);
  a22=(a19/a21);
  a23=arg[1]? arg[1][0] : 0;
  a23=sin(a23);
  a24=(a23*a13);
  a02=sin(a02);
  a25=(a02*a06);
  a26=(a24+a25);
  a27=arg[3]? arg[3][0] : 0;
  a27=cos(a27);
  a28=arg[0]? arg[0][4] : 0;
  a29=(a27*a28);
  a26=(a26+a29);
  a30=arg[2]? arg[2][0] : 0;
  a26=(a26+a30);
  a31=arg[1]? arg[1][2] : 0;
  a31=sin(a31);
  a32=(a31*a13);
  a26=(a26-a32);
  a04=sin(a04);
  a33=(a04*a06);
  a26=(a26-a33);
  a34=arg[3]? arg[3][3] : 0;
  a34=cos(a34);
  a35=(a34*a28);
  a26=(a26-a35);
  a36=arg[2]? arg[2][3] : 0;
  a26=(a26-a36);
  a37=casadi_sq(a26);
  a22=(a22*a37);
  a18=(a18+a22);
  a18=sqrt(a18);
  a18=(a17*a18);
  a26=(a01*a26);
  a26=(a26/a20);
  a10=(a26*a10);
  a10=(a10*a14);
  a18=(a18+a10);
  a12=(a12*a26);
  a12=(a12*a16);
  a18=(a18-a12);
  if (res[0]!=0) res[0][1]=a18;
  a18=2.;
  a18=(a18/a20);
  a20=arg[7]? arg[7][0] : 0;
  a20=(a18*a20);
  a12=(a19*a20);
  a26=casadi_sq(a08);
  a05=(a05+a26);
  a00=casadi_sq(a00);
  a00=(a11*a00);
  a05=(a05+a00);
  a00=-2.;
  a09=(a00*a09);
  a09=(a09*a08);
  a05=(a05+a09);
  a05=sqrt(a05);
  a07=(a07/a05);
  a07=asin(a07);
  a03=(a03+a07);
  a07=sin(a03);
  a16=(a16*a07);
  a07=arg[6]? arg[6][0] : 0;
  a05=(a07/a21);
  a09=(a05*a30);
  a08=(a16*a09);
  a26=(a19*a08);
  a12=(a12+a26);
  a26=(a05*a36);
  a03=cos(a03);
  a14=(a14*a03);
  a03=(a26*a14);
  a10=(a19*a03);
  a12=(a12+a10);
  a10=(a05*a16);
  a22=(a24*a10);
  a37=(a19*a22);
  a12=(a12+a37);
  a37=(a05*a14);
  a38=(a32*a37);
  a39=(a19*a38);
  a12=(a12+a39);
  a39=(a25*a10);
  a40=(a19*a39);
  a12=(a12+a40);
  a40=(a33*a37);
  a41=(a19*a40);
  a12=(a12+a41);
  a41=(a29*a10);
  a42=(a19*a41);
  a12=(a12+a42);
  a42=(a35*a37);
  a43=(a19*a42);
  a12=(a12+a43);
  a01=(a01*a07);
  a12=(a12+a01);
  a43=2.5000000000000000e-01;
  a44=arg[7]? arg[7][1] : 0;
  a18=(a18*a44);
  a44=(a43*a18);
  a12=(a12+a44);
  a26=(a26*a16);
  a16=(a43*a26);
  a12=(a12+a16);
  a09=(a09*a14);
  a14=(a43*a09);
  a12=(a12+a14);
  a14=(a32*a10);
  a16=(a43*a14);
  a12=(a12+a16);
  a16=(a24*a37);
  a44=(a43*a16);
  a12=(a12+a44);
  a44=(a33*a10);
  a45=(a43*a44);
  a12=(a12+a45);
  a45=(a25*a37);
  a46=(a43*a45);
  a12=(a12+a46);
  a10=(a35*a10);
  a46=(a43*a10);
  a12=(a12+a46);
  a37=(a29*a37);
  a46=(a43*a37);
  a12=(a12+a46);
  a05=(a05*a17);
  a17=4.;
  a17=(a17*a21);
  a21=casadi_sq(a30);
  a46=casadi_sq(a36);
  a21=(a21+a46);
  a17=(a17-a21);
  a21=casadi_sq(a02);
  a21=(a11*a21);
  a17=(a17-a21);
  a21=casadi_sq(a04);
  a21=(a11*a21);
  a17=(a17-a21);
  a21=(2.*a30);
  a46=(a24*a21);
  a17=(a17-a46);
  a46=(a25*a21);
  a17=(a17-a46);
  a24=(2.*a24);
  a46=(a25*a24);
  a17=(a17-a46);
  a21=(a29*a21);
  a17=(a17-a21);
  a24=(a29*a24);
  a17=(a17-a24);
  a24=(2.*a36);
  a21=(a32*a24);
  a17=(a17-a21);
  a21=(a33*a24);
  a17=(a17-a21);
  a32=(2.*a32);
  a21=(a33*a32);
  a17=(a17-a21);
  a24=(a35*a24);
  a17=(a17-a24);
  a32=(a35*a32);
  a17=(a17-a32);
  a32=casadi_sq(a13);
  a24=casadi_sq(a23);
  a24=(a32*a24);
  a17=(a17-a24);
  a24=casadi_sq(a31);
  a24=(a32*a24);
  a17=(a17-a24);
  a24=casadi_sq(a28);
  a21=casadi_sq(a27);
  a21=(a24*a21);
  a17=(a17-a21);
  a21=casadi_sq(a34);
  a21=(a24*a21);
  a17=(a17-a21);
  a25=(a00*a25);
  a25=(a25*a29);
  a17=(a17+a25);
  a00=(a00*a33);
  a00=(a00*a35);
  a17=(a17+a00);
  a00=(2.*a30);
  a00=(a00*a36);
  a17=(a17+a00);
  a11=(2.*a11);
  a11=(a11*a02);
  a11=(a11*a04);
  a17=(a17+a11);
  a11=(2.*a23);
  a11=(a11*a31);
  a11=(a11*a32);
  a17=(a17+a11);
  a11=(2.*a23);
  a11=(a11*a36);
  a11=(a11*a13);
  a17=(a17+a11);
  a11=(2.*a02);
  a11=(a11*a36);
  a11=(a11*a06);
  a17=(a17+a11);
  a11=(2.*a27);
  a11=(a11*a34);
  a11=(a11*a24);
  a17=(a17+a11);
  a11=(2.*a27);
  a11=(a11*a36);
  a11=(a11*a28);
  a17=(a17+a11);
  a11=(2.*a31);
  a11=(a11*a30);
  a11=(a11*a13);
  a17=(a17+a11);
  a11=(2.*a04);
  a11=(a11*a30);
  a11=(a11*a06);
  a17=(a17+a11);
  a11=(2.*a34);
  a11=(a11*a30);
  a11=(a11*a28);
  a17=(a17+a11);
  a11=(2.*a23);
  a11=(a11*a04);
  a11=(a11*a13);
  a11=(a11*a06);
  a17=(a17+a11);
  a23=(2.*a23);
  a23=(a23*a34);
  a23=(a23*a13);
  a23=(a23*a28);
  a17=(a17+a23);
  a23=(2.*a02);
  a23=(a23*a31);
  a23=(a23*a13);
  a23=(a23*a06);
  a17=(a17+a23);
  a02=(2.*a02);
  a02=(a02*a34);
  a02=(a02*a06);
  a02=(a02*a28);
  a17=(a17+a02);
  a02=(2.*a27);
  a02=(a02*a31);
  a02=(a02*a13);
  a02=(a02*a28);
  a17=(a17+a02);
  a27=(2.*a27);
  a27=(a27*a04);
  a27=(a27*a06);
  a27=(a27*a28);
  a17=(a17+a27);
  a17=sqrt(a17);
  a05=(a05*a17);
  a17=(a43*a05);
  a12=(a12+a17);
  if (res[1]!=0) res[1][0]=a12;
  a18=(a19*a18);
  a26=(a19*a26);
  a18=(a18+a26);
  a09=(a19*a09);
  a18=(a18+a09);
  a14=(a19*a14);
  a18=(a18+a14);
  a16=(a19*a16);
  a18=(a18+a16);
  a44=(a19*a44);
  a18=(a18+a44);
  a45=(a19*a45);
  a18=(a18+a45);
  a10=(a19*a10);
  a18=(a18+a10);
  a37=(a19*a37);
  a18=(a18+a37);
  a19=(a19*a05);
  a18=(a18+a19);
  a18=(a18+a01);
  a20=(a43*a20);
  a18=(a18+a20);
  a08=(a43*a08);
  a18=(a18+a08);
  a03=(a43*a03);
  a18=(a18+a03);
  a22=(a43*a22);
  a18=(a18+a22);
  a38=(a43*a38);
  a18=(a18+a38);
  a39=(a43*a39);
  a18=(a18+a39);
  a40=(a43*a40);
  a18=(a18+a40);
  a41=(a43*a41);
  a18=(a18+a41);
  a43=(a43*a42);
  a18=(a18+a43);
  if (res[1]!=0) res[1][1]=a18;
  a18=-5.0000000000000000e-01;
  a18=(a18*a15);
  a18=(a18*a07);
  if (res[2]!=0) res[2][0]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_body(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f10(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_body_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_body_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_body_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_body_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_body_n_in(void) { return 8;}

CASADI_SYMBOL_EXPORT casadi_int full_body_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real full_body_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_body_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "y";
    case 5: return "cg";
    case 6: return "W_b";
    case 7: return "rho";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_body_name_out(casadi_int i) {
  switch (i) {
    case 0: return "cg_xy";
    case 1: return "P";
    case 2: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_body_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    case 5: return casadi_s1;
    case 6: return casadi_s3;
    case 7: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_body_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s4;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_body_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_body_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* full_traction:(geom[7],theta[4],h[6],alpha[6],y[4],cg[3],u[3],loads[2],M_k[2])->(A[190],b[10],normal[18],tangent[18]) */
static int casadi_f11(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86;
  a00=arg[3]? arg[3][0] : 0;
  a01=sin(a00);
  if (res[0]!=0) res[0][0]=a01;
  a02=0.;
  if (res[0]!=0) res[0][1]=a02;
  a00=cos(a00);
  if (res[0]!=0) res[0][2]=a00;
  a03=arg[4]? arg[4][0] : 0;
  a04=(a00*a03);
  if (res[0]!=0) res[0][3]=a04;
  a05=arg[2]? arg[2][0] : 0;
  a06=(a01*a05);
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[1]? arg[1][1] : 0;
  a09=cos(a08);
  a09=(a07*a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=arg[1]? arg[1][0] : 0;
  a12=cos(a11);
  a12=(a10*a12);
  a13=arg[0]? arg[0][4] : 0;
  a14=(a01*a13);
  a14=(a12-a14);
  a15=(a09+a14);
  a16=(a00*a15);
  a06=(a06-a16);
  if (res[0]!=0) res[0][4]=a06;
  a06=(a01*a03);
  a06=(-a06);
  if (res[0]!=0) res[0][5]=a06;
  a17=(a00*a13);
  a18=sin(a11);
  a18=(a10*a18);
  a19=(a17+a18);
  a20=(a01*a19);
  a21=(a00*a14);
  a20=(a20+a21);
  a20=(-a20);
  if (res[0]!=0) res[0][6]=a20;
  a20=sin(a08);
  a20=(a07*a20);
  a21=(a19+a20);
  a22=(a01*a21);
  a16=(a16+a22);
  a16=(-a16);
  if (res[0]!=0) res[0][7]=a16;
  if (res[0]!=0) res[0][8]=a02;
  if (res[0]!=0) res[0][9]=a02;
  a16=arg[3]? arg[3][1] : 0;
  a22=sin(a16);
  if (res[0]!=0) res[0][10]=a22;
  if (res[0]!=0) res[0][11]=a02;
  a16=cos(a16);
  if (res[0]!=0) res[0][12]=a16;
  a23=arg[4]? arg[4][1] : 0;
  a24=(a16*a23);
  if (res[0]!=0) res[0][13]=a24;
  a25=(a19+a05);
  a26=arg[0]? arg[0][1] : 0;
  a27=arg[0]? arg[0][5] : 0;
  a11=(a11+a27);
  a28=sin(a11);
  a28=(a26*a28);
  a25=(a25-a28);
  a29=(a16*a13);
  a30=(a25-a29);
  a31=(a22*a30);
  a11=cos(a11);
  a11=(a26*a11);
  a32=(a22*a13);
  a32=(a11-a32);
  a33=(a32+a09);
  a34=(a16*a33);
  a31=(a31-a34);
  if (res[0]!=0) res[0][14]=a31;
  a31=(a22*a23);
  a31=(-a31);
  if (res[0]!=0) res[0][15]=a31;
  a29=(a29+a28);
  a35=(a22*a29);
  a36=(a16*a32);
  a35=(a35+a36);
  a35=(-a35);
  if (res[0]!=0) res[0][16]=a35;
  a35=(a20+a29);
  a36=(a22*a35);
  a34=(a34+a36);
  a34=(-a34);
  if (res[0]!=0) res[0][17]=a34;
  if (res[0]!=0) res[0][18]=a02;
  if (res[0]!=0) res[0][19]=a02;
  a34=arg[3]? arg[3][2] : 0;
  a36=sin(a34);
  if (res[0]!=0) res[0][20]=a36;
  if (res[0]!=0) res[0][21]=a02;
  a34=cos(a34);
  if (res[0]!=0) res[0][22]=a34;
  a37=arg[4]? arg[4][2] : 0;
  a38=(a34*a37);
  if (res[0]!=0) res[0][23]=a38;
  a39=(a21+a05);
  a40=arg[0]? arg[0][2] : 0;
  a41=arg[0]? arg[0][6] : 0;
  a42=(a08+a41);
  a43=sin(a42);
  a43=(a40*a43);
  a44=(a39-a43);
  a45=(a34*a13);
  a46=(a44-a45);
  a47=(a36*a46);
  a42=cos(a42);
  a48=(a42*a40);
  a49=(a36*a13);
  a49=(a48-a49);
  a50=(a34*a49);
  a47=(a47-a50);
  if (res[0]!=0) res[0][24]=a47;
  a47=(a36*a37);
  a47=(-a47);
  if (res[0]!=0) res[0][25]=a47;
  if (res[0]!=0) res[0][26]=a02;
  a45=(a45+a43);
  a51=(a36*a45);
  a50=(a50+a51);
  a50=(-a50);
  if (res[0]!=0) res[0][27]=a50;
  if (res[0]!=0) res[0][28]=a02;
  if (res[0]!=0) res[0][29]=a02;
  a50=arg[3]? arg[3][3] : 0;
  a51=sin(a50);
  if (res[0]!=0) res[0][30]=a51;
  if (res[0]!=0) res[0][31]=a02;
  a50=cos(a50);
  if (res[0]!=0) res[0][32]=a50;
  a52=(a50*a03);
  a53=(-a52);
  if (res[0]!=0) res[0][33]=a53;
  a53=arg[2]? arg[2][3] : 0;
  a54=(a51*a53);
  a55=arg[1]? arg[1][3] : 0;
  a56=cos(a55);
  a56=(a07*a56);
  a57=arg[1]? arg[1][2] : 0;
  a58=cos(a57);
  a58=(a10*a58);
  a59=(a51*a13);
  a59=(a58-a59);
  a60=(a56+a59);
  a61=(a50*a60);
  a54=(a54-a61);
  if (res[0]!=0) res[0][34]=a54;
  a03=(a51*a03);
  if (res[0]!=0) res[0][35]=a03;
  if (res[0]!=0) res[0][36]=a02;
  if (res[0]!=0) res[0][37]=a02;
  a54=sin(a57);
  a54=(a10*a54);
  a62=(a50*a13);
  a63=(a54+a62);
  a64=(a51*a63);
  a65=(a50*a59);
  a64=(a64+a65);
  a64=(-a64);
  if (res[0]!=0) res[0][38]=a64;
  a64=sin(a55);
  a64=(a07*a64);
  a65=(a63+a64);
  a66=(a51*a65);
  a61=(a61+a66);
  a61=(-a61);
  if (res[0]!=0) res[0][39]=a61;
  a61=arg[3]? arg[3][4] : 0;
  a66=sin(a61);
  if (res[0]!=0) res[0][40]=a66;
  if (res[0]!=0) res[0][41]=a02;
  a61=cos(a61);
  if (res[0]!=0) res[0][42]=a61;
  a67=(a61*a23);
  a68=(-a67);
  if (res[0]!=0) res[0][43]=a68;
  a68=(a63+a53);
  a57=(a57+a27);
  a69=sin(a57);
  a69=(a26*a69);
  a68=(a68-a69);
  a70=(a61*a13);
  a71=(a68-a70);
  a72=(a66*a71);
  a57=cos(a57);
  a57=(a26*a57);
  a73=(a66*a13);
  a73=(a57-a73);
  a74=(a56+a73);
  a75=(a61*a74);
  a72=(a72-a75);
  if (res[0]!=0) res[0][44]=a72;
  a23=(a66*a23);
  if (res[0]!=0) res[0][45]=a23;
  if (res[0]!=0) res[0][46]=a02;
  if (res[0]!=0) res[0][47]=a02;
  a70=(a70+a69);
  a72=(a66*a70);
  a76=(a61*a73);
  a72=(a72+a76);
  a72=(-a72);
  if (res[0]!=0) res[0][48]=a72;
  a72=(a64+a70);
  a76=(a66*a72);
  a75=(a75+a76);
  a75=(-a75);
  if (res[0]!=0) res[0][49]=a75;
  a75=arg[3]? arg[3][5] : 0;
  a76=sin(a75);
  if (res[0]!=0) res[0][50]=a76;
  if (res[0]!=0) res[0][51]=a02;
  a75=cos(a75);
  if (res[0]!=0) res[0][52]=a75;
  a77=(a75*a37);
  a78=(-a77);
  if (res[0]!=0) res[0][53]=a78;
  a78=(a65+a53);
  a79=(a55+a41);
  a80=sin(a79);
  a80=(a40*a80);
  a81=(a78-a80);
  a82=(a75*a13);
  a83=(a81-a82);
  a84=(a76*a83);
  a79=cos(a79);
  a85=(a79*a40);
  a13=(a76*a13);
  a13=(a85-a13);
  a86=(a75*a13);
  a84=(a84-a86);
  if (res[0]!=0) res[0][54]=a84;
  a37=(a76*a37);
  if (res[0]!=0) res[0][55]=a37;
  if (res[0]!=0) res[0][56]=a02;
  if (res[0]!=0) res[0][57]=a02;
  if (res[0]!=0) res[0][58]=a02;
  a82=(a82+a80);
  a84=(a76*a82);
  a86=(a86+a84);
  a86=(-a86);
  if (res[0]!=0) res[0][59]=a86;
  if (res[0]!=0) res[0][60]=a00;
  if (res[0]!=0) res[0][61]=a02;
  a86=(-a01);
  if (res[0]!=0) res[0][62]=a86;
  if (res[0]!=0) res[0][63]=a06;
  a06=(a01*a15);
  a84=(a00*a05);
  a84=(a06+a84);
  if (res[0]!=0) res[0][64]=a84;
  a04=(-a04);
  if (res[0]!=0) res[0][65]=a04;
  a14=(a01*a14);
  a19=(a00*a19);
  a14=(a14-a19);
  if (res[0]!=0) res[0][66]=a14;
  a21=(a00*a21);
  a06=(a06-a21);
  if (res[0]!=0) res[0][67]=a06;
  if (res[0]!=0) res[0][68]=a02;
  if (res[0]!=0) res[0][69]=a02;
  if (res[0]!=0) res[0][70]=a16;
  if (res[0]!=0) res[0][71]=a02;
  a06=(-a22);
  if (res[0]!=0) res[0][72]=a06;
  if (res[0]!=0) res[0][73]=a31;
  a31=(a22*a33);
  a21=(a16*a30);
  a21=(a31+a21);
  if (res[0]!=0) res[0][74]=a21;
  a24=(-a24);
  if (res[0]!=0) res[0][75]=a24;
  a32=(a22*a32);
  a29=(a16*a29);
  a32=(a32-a29);
  if (res[0]!=0) res[0][76]=a32;
  a35=(a16*a35);
  a31=(a31-a35);
  if (res[0]!=0) res[0][77]=a31;
  if (res[0]!=0) res[0][78]=a02;
  if (res[0]!=0) res[0][79]=a02;
  if (res[0]!=0) res[0][80]=a34;
  if (res[0]!=0) res[0][81]=a02;
  a31=(-a36);
  if (res[0]!=0) res[0][82]=a31;
  if (res[0]!=0) res[0][83]=a47;
  a47=(a36*a49);
  a35=(a34*a46);
  a35=(a47+a35);
  if (res[0]!=0) res[0][84]=a35;
  a38=(-a38);
  if (res[0]!=0) res[0][85]=a38;
  if (res[0]!=0) res[0][86]=a02;
  a45=(a34*a45);
  a47=(a47-a45);
  if (res[0]!=0) res[0][87]=a47;
  if (res[0]!=0) res[0][88]=a02;
  if (res[0]!=0) res[0][89]=a02;
  if (res[0]!=0) res[0][90]=a50;
  if (res[0]!=0) res[0][91]=a02;
  a47=(-a51);
  if (res[0]!=0) res[0][92]=a47;
  if (res[0]!=0) res[0][93]=a03;
  a03=(a51*a60);
  a45=(a50*a53);
  a45=(a03+a45);
  if (res[0]!=0) res[0][94]=a45;
  if (res[0]!=0) res[0][95]=a52;
  if (res[0]!=0) res[0][96]=a02;
  if (res[0]!=0) res[0][97]=a02;
  a59=(a51*a59);
  a63=(a50*a63);
  a59=(a59-a63);
  if (res[0]!=0) res[0][98]=a59;
  a65=(a50*a65);
  a03=(a03-a65);
  if (res[0]!=0) res[0][99]=a03;
  if (res[0]!=0) res[0][100]=a61;
  if (res[0]!=0) res[0][101]=a02;
  a03=(-a66);
  if (res[0]!=0) res[0][102]=a03;
  if (res[0]!=0) res[0][103]=a23;
  a23=(a66*a74);
  a65=(a61*a71);
  a65=(a23+a65);
  if (res[0]!=0) res[0][104]=a65;
  if (res[0]!=0) res[0][105]=a67;
  if (res[0]!=0) res[0][106]=a02;
  if (res[0]!=0) res[0][107]=a02;
  a73=(a66*a73);
  a70=(a61*a70);
  a73=(a73-a70);
  if (res[0]!=0) res[0][108]=a73;
  a72=(a61*a72);
  a23=(a23-a72);
  if (res[0]!=0) res[0][109]=a23;
  if (res[0]!=0) res[0][110]=a75;
  if (res[0]!=0) res[0][111]=a02;
  a23=(-a76);
  if (res[0]!=0) res[0][112]=a23;
  if (res[0]!=0) res[0][113]=a37;
  a37=(a76*a13);
  a72=(a75*a83);
  a72=(a37+a72);
  if (res[0]!=0) res[0][114]=a72;
  if (res[0]!=0) res[0][115]=a77;
  if (res[0]!=0) res[0][116]=a02;
  if (res[0]!=0) res[0][117]=a02;
  if (res[0]!=0) res[0][118]=a02;
  a82=(a75*a82);
  a37=(a37-a82);
  if (res[0]!=0) res[0][119]=a37;
  if (res[0]!=0) res[0][120]=a02;
  a37=1.;
  if (res[0]!=0) res[0][121]=a37;
  if (res[0]!=0) res[0][122]=a02;
  a82=(-a05);
  if (res[0]!=0) res[0][123]=a82;
  if (res[0]!=0) res[0][124]=a02;
  if (res[0]!=0) res[0][125]=a15;
  if (res[0]!=0) res[0][126]=a02;
  if (res[0]!=0) res[0][127]=a02;
  if (res[0]!=0) res[0][128]=a02;
  if (res[0]!=0) res[0][129]=a02;
  if (res[0]!=0) res[0][130]=a02;
  if (res[0]!=0) res[0][131]=a37;
  if (res[0]!=0) res[0][132]=a02;
  a30=(-a30);
  if (res[0]!=0) res[0][133]=a30;
  if (res[0]!=0) res[0][134]=a02;
  if (res[0]!=0) res[0][135]=a33;
  if (res[0]!=0) res[0][136]=a02;
  if (res[0]!=0) res[0][137]=a02;
  if (res[0]!=0) res[0][138]=a02;
  if (res[0]!=0) res[0][139]=a02;
  if (res[0]!=0) res[0][140]=a02;
  if (res[0]!=0) res[0][141]=a37;
  if (res[0]!=0) res[0][142]=a02;
  a46=(-a46);
  if (res[0]!=0) res[0][143]=a46;
  if (res[0]!=0) res[0][144]=a02;
  if (res[0]!=0) res[0][145]=a49;
  if (res[0]!=0) res[0][146]=a02;
  if (res[0]!=0) res[0][147]=a02;
  if (res[0]!=0) res[0][148]=a02;
  if (res[0]!=0) res[0][149]=a02;
  if (res[0]!=0) res[0][150]=a02;
  if (res[0]!=0) res[0][151]=a37;
  if (res[0]!=0) res[0][152]=a02;
  a49=(-a53);
  if (res[0]!=0) res[0][153]=a49;
  if (res[0]!=0) res[0][154]=a02;
  if (res[0]!=0) res[0][155]=a60;
  if (res[0]!=0) res[0][156]=a02;
  if (res[0]!=0) res[0][157]=a02;
  if (res[0]!=0) res[0][158]=a02;
  if (res[0]!=0) res[0][159]=a02;
  if (res[0]!=0) res[0][160]=a02;
  if (res[0]!=0) res[0][161]=a37;
  if (res[0]!=0) res[0][162]=a02;
  a71=(-a71);
  if (res[0]!=0) res[0][163]=a71;
  if (res[0]!=0) res[0][164]=a02;
  if (res[0]!=0) res[0][165]=a74;
  if (res[0]!=0) res[0][166]=a02;
  if (res[0]!=0) res[0][167]=a02;
  if (res[0]!=0) res[0][168]=a02;
  if (res[0]!=0) res[0][169]=a02;
  if (res[0]!=0) res[0][170]=a02;
  if (res[0]!=0) res[0][171]=a37;
  if (res[0]!=0) res[0][172]=a02;
  a83=(-a83);
  if (res[0]!=0) res[0][173]=a83;
  if (res[0]!=0) res[0][174]=a02;
  if (res[0]!=0) res[0][175]=a13;
  if (res[0]!=0) res[0][176]=a02;
  if (res[0]!=0) res[0][177]=a02;
  if (res[0]!=0) res[0][178]=a02;
  if (res[0]!=0) res[0][179]=a02;
  if (res[0]!=0) res[0][180]=a02;
  if (res[0]!=0) res[0][181]=a02;
  if (res[0]!=0) res[0][182]=a02;
  if (res[0]!=0) res[0][183]=a02;
  if (res[0]!=0) res[0][184]=a02;
  if (res[0]!=0) res[0][185]=a02;
  if (res[0]!=0) res[0][186]=a02;
  if (res[0]!=0) res[0][187]=a37;
  if (res[0]!=0) res[0][188]=a02;
  if (res[0]!=0) res[0][189]=a37;
  a13=arg[7]? arg[7][0] : 0;
  a83=6.;
  a74=arg[7]? arg[7][1] : 0;
  a83=(a83*a74);
  a83=(a13+a83);
  a71=arg[6]? arg[6][0] : 0;
  a60=(a83*a71);
  a60=(-a60);
  if (res[1]!=0) res[1][0]=a60;
  a60=arg[6]? arg[6][1] : 0;
  a49=(a83*a60);
  a49=(-a49);
  if (res[1]!=0) res[1][1]=a49;
  a49=arg[6]? arg[6][2] : 0;
  a83=(a83*a49);
  a83=(-a83);
  if (res[1]!=0) res[1][2]=a83;
  a83=5.0000000000000000e-01;
  a46=(a83*a13);
  a78=(a39+a78);
  a33=-2.5000000000000000e-01;
  a39=(a39-a53);
  a39=(a39-a54);
  a39=(a39-a62);
  a39=(a39-a64);
  a30=casadi_sq(a39);
  a33=(a33*a30);
  a30=arg[4]? arg[4][3] : 0;
  a15=casadi_sq(a30);
  a33=(a33/a15);
  a37=(a37+a33);
  a37=sqrt(a37);
  a37=(2.*a37);
  a08=(a83*a08);
  a08=(a41+a08);
  a55=(a83*a55);
  a08=(a08+a55);
  a55=cos(a41);
  a55=(a07*a55);
  a55=(a40-a55);
  a33=casadi_sq(a55);
  a41=sin(a41);
  a15=casadi_sq(a41);
  a82=casadi_sq(a07);
  a15=(a15*a82);
  a33=(a33+a15);
  a33=sqrt(a33);
  a33=(a26/a33);
  a15=sin(a27);
  a15=(a26*a15);
  a15=(-a15);
  a82=cos(a27);
  a26=(a26*a82);
  a10=(a10-a26);
  a15=atan2(a15,a10);
  a27=(a27-a15);
  a27=sin(a27);
  a33=(a33*a27);
  a33=asin(a33);
  a08=(a08+a33);
  a41=(a41*a07);
  a41=atan2(a41,a55);
  a08=(a08+a41);
  a41=sin(a08);
  a55=arg[5]? arg[5][0] : 0;
  a07=(a41*a55);
  a33=(a37*a07);
  a78=(a78+a33);
  a39=(a39/a30);
  a30=arg[5]? arg[5][1] : 0;
  a33=(a39*a30);
  a78=(a78+a33);
  a08=cos(a08);
  a33=arg[5]? arg[5][2] : 0;
  a27=(a08*a33);
  a15=(a37*a27);
  a78=(a78-a15);
  a78=(a46*a78);
  a15=(a78*a60);
  a10=(a74*a60);
  a26=(a25*a10);
  a15=(a15+a26);
  a26=(a44*a10);
  a15=(a15+a26);
  a26=(a68*a10);
  a15=(a15+a26);
  a26=(a81*a10);
  a15=(a15+a26);
  a17=(a17+a05);
  a05=(a17*a10);
  a15=(a15+a05);
  a62=(a62+a53);
  a53=(a10*a62);
  a15=(a15+a53);
  a37=(a37*a30);
  a27=(a39*a27);
  a37=(a37+a27);
  a39=(a39*a07);
  a37=(a37-a39);
  a46=(a37*a46);
  a46=(a46*a49);
  a15=(a15-a46);
  if (res[1]!=0) res[1][3]=a15;
  a15=(a09+a12);
  a46=(a15*a74);
  a46=(a46*a49);
  a78=(a78*a71);
  a39=(a74*a71);
  a25=(a39*a25);
  a78=(a78+a25);
  a44=(a39*a44);
  a78=(a78+a44);
  a68=(a39*a68);
  a78=(a78+a68);
  a81=(a39*a81);
  a78=(a78+a81);
  a17=(a39*a17);
  a78=(a78+a17);
  a62=(a39*a62);
  a78=(a78+a62);
  a46=(a46-a78);
  a78=(a56+a58);
  a62=(a78*a74);
  a62=(a62*a49);
  a46=(a46+a62);
  a09=(a11+a09);
  a62=(a09*a74);
  a62=(a62*a49);
  a46=(a46+a62);
  a56=(a56+a57);
  a62=(a56*a74);
  a62=(a62*a49);
  a46=(a46+a62);
  a08=(a08*a55);
  a41=(a41*a33);
  a08=(a08+a41);
  a41=(a08*a13);
  a41=(a41*a49);
  a46=(a46-a41);
  a42=(a42*a74);
  a42=(a42*a49);
  a42=(a42*a40);
  a46=(a46+a42);
  a79=(a79*a74);
  a79=(a79*a49);
  a79=(a79*a40);
  a46=(a46+a79);
  if (res[1]!=0) res[1][4]=a46;
  a08=(a08*a13);
  a08=(a08*a60);
  a60=(a15*a10);
  a46=(a78*a10);
  a60=(a60+a46);
  a46=(a09*a10);
  a60=(a60+a46);
  a46=(a56*a10);
  a60=(a60+a46);
  a46=(a48*a10);
  a60=(a60+a46);
  a10=(a85*a10);
  a60=(a60+a10);
  a08=(a08-a60);
  a83=(a83*a37);
  a83=(a83*a13);
  a83=(a83*a71);
  a08=(a08+a83);
  if (res[1]!=0) res[1][5]=a08;
  a08=arg[8]? arg[8][0] : 0;
  a83=(a39*a28);
  a08=(a08+a83);
  a83=(a39*a18);
  a08=(a08+a83);
  a83=(a74*a49);
  a11=(a83*a11);
  a08=(a08+a11);
  a12=(a83*a12);
  a08=(a08+a12);
  if (res[1]!=0) res[1][6]=a08;
  a15=(a15*a49);
  a09=(a09*a49);
  a15=(a15+a09);
  a48=(a48*a49);
  a15=(a15+a48);
  a43=(a43*a71);
  a15=(a15+a43);
  a28=(a20+a28);
  a28=(a71*a28);
  a15=(a15+a28);
  a20=(a20+a18);
  a20=(a71*a20);
  a15=(a15+a20);
  a15=(a74*a15);
  if (res[1]!=0) res[1][7]=a15;
  a15=arg[8]? arg[8][1] : 0;
  a20=(a39*a54);
  a15=(a15+a20);
  a39=(a39*a69);
  a15=(a15+a39);
  a58=(a83*a58);
  a15=(a15+a58);
  a83=(a83*a57);
  a15=(a15+a83);
  if (res[1]!=0) res[1][8]=a15;
  a78=(a78*a49);
  a56=(a56*a49);
  a78=(a78+a56);
  a85=(a85*a49);
  a78=(a78+a85);
  a80=(a80*a71);
  a78=(a78+a80);
  a54=(a54+a64);
  a54=(a71*a54);
  a78=(a78+a54);
  a64=(a64+a69);
  a71=(a71*a64);
  a78=(a78+a71);
  a74=(a74*a78);
  if (res[1]!=0) res[1][9]=a74;
  if (res[2]!=0) res[2][0]=a01;
  if (res[2]!=0) res[2][1]=a02;
  if (res[2]!=0) res[2][2]=a00;
  if (res[2]!=0) res[2][3]=a22;
  if (res[2]!=0) res[2][4]=a02;
  if (res[2]!=0) res[2][5]=a16;
  if (res[2]!=0) res[2][6]=a36;
  if (res[2]!=0) res[2][7]=a02;
  if (res[2]!=0) res[2][8]=a34;
  if (res[2]!=0) res[2][9]=a51;
  if (res[2]!=0) res[2][10]=a02;
  if (res[2]!=0) res[2][11]=a50;
  if (res[2]!=0) res[2][12]=a66;
  if (res[2]!=0) res[2][13]=a02;
  if (res[2]!=0) res[2][14]=a61;
  if (res[2]!=0) res[2][15]=a76;
  if (res[2]!=0) res[2][16]=a02;
  if (res[2]!=0) res[2][17]=a75;
  if (res[3]!=0) res[3][0]=a00;
  if (res[3]!=0) res[3][1]=a02;
  if (res[3]!=0) res[3][2]=a86;
  if (res[3]!=0) res[3][3]=a16;
  if (res[3]!=0) res[3][4]=a02;
  if (res[3]!=0) res[3][5]=a06;
  if (res[3]!=0) res[3][6]=a34;
  if (res[3]!=0) res[3][7]=a02;
  if (res[3]!=0) res[3][8]=a31;
  if (res[3]!=0) res[3][9]=a50;
  if (res[3]!=0) res[3][10]=a02;
  if (res[3]!=0) res[3][11]=a47;
  if (res[3]!=0) res[3][12]=a61;
  if (res[3]!=0) res[3][13]=a02;
  if (res[3]!=0) res[3][14]=a03;
  if (res[3]!=0) res[3][15]=a75;
  if (res[3]!=0) res[3][16]=a02;
  if (res[3]!=0) res[3][17]=a23;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_traction(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f11(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int full_traction_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void full_traction_release(int mem) {
}

CASADI_SYMBOL_EXPORT void full_traction_incref(void) {
}

CASADI_SYMBOL_EXPORT void full_traction_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int full_traction_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int full_traction_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real full_traction_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_traction_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "theta";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "y";
    case 5: return "cg";
    case 6: return "u";
    case 7: return "loads";
    case 8: return "M_k";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* full_traction_name_out(casadi_int i) {
  switch (i) {
    case 0: return "A";
    case 1: return "b";
    case 2: return "normal";
    case 3: return "tangent";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_traction_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s2;
    case 2: return casadi_s7;
    case 3: return casadi_s7;
    case 4: return casadi_s2;
    case 5: return casadi_s1;
    case 6: return casadi_s1;
    case 7: return casadi_s4;
    case 8: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* full_traction_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s10;
    case 1: return casadi_s5;
    case 2: return casadi_s8;
    case 3: return casadi_s8;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int full_traction_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int full_traction_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* grip_A:(N[3],T[3],friction,face_friction,cohesion)->(rows[9],limits[3],margins[6]) */
static int casadi_f12(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[3]? arg[3][0] : 0;
  a02=(a00*a01);
  a03=arg[1]? arg[1][0] : 0;
  a02=(a02-a03);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a00*a01);
  a02=(a03+a02);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a00;
  a02=arg[4]? arg[4][0] : 0;
  a04=arg[1]? arg[1][1] : 0;
  a05=(a02-a04);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[2]? arg[2][0] : 0;
  a08=(a06*a07);
  a05=(a05+a08);
  if (res[0]!=0) res[0][3]=a05;
  a05=(a04+a02);
  a08=(a06*a07);
  a05=(a05+a08);
  if (res[0]!=0) res[0][4]=a05;
  if (res[0]!=0) res[0][5]=a06;
  a05=arg[1]? arg[1][2] : 0;
  a08=(a02-a05);
  a09=arg[0]? arg[0][2] : 0;
  a10=(a09*a07);
  a08=(a08+a10);
  if (res[0]!=0) res[0][6]=a08;
  a08=(a05+a02);
  a10=(a09*a07);
  a08=(a08+a10);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a09;
  a08=(a00*a01);
  if (res[1]!=0) res[1][0]=a08;
  a08=0.;
  a10=(a06<=a08);
  a10=(!a10);
  a11=(a06*a07);
  a11=(a02+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a09<=a08);
  a10=(!a10);
  a11=(a09*a07);
  a11=(a02+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][2]=a10;
  a01=(a00*a01);
  a03=casadi_fabs(a03);
  a01=(a01-a03);
  if (res[2]!=0) res[2][0]=a01;
  if (res[2]!=0) res[2][1]=a00;
  a00=(a06<=a08);
  a00=(!a00);
  a01=(a06*a07);
  a01=(a02+a01);
  a00=(a00?a01:0);
  a04=casadi_fabs(a04);
  a00=(a00-a04);
  if (res[2]!=0) res[2][2]=a00;
  if (res[2]!=0) res[2][3]=a06;
  a08=(a09<=a08);
  a08=(!a08);
  a07=(a09*a07);
  a02=(a02+a07);
  a08=(a08?a02:0);
  a05=casadi_fabs(a05);
  a08=(a08-a05);
  if (res[2]!=0) res[2][4]=a08;
  if (res[2]!=0) res[2][5]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f12(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int grip_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void grip_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void grip_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void grip_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int grip_A_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int grip_A_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real grip_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int grip_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_grip_A:(N[3x4096],T[3x4096],friction[1x4096],face_friction[1x4096],cohesion[1x4096])->(rows[9x4096],limits[3x4096],margins[6x4096]) */
static int casadi_f13(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f13(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_grip_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_grip_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_A_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_A_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_grip_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_grip_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* map128_grip_A:(N[3x128],T[3x128],friction[1x128],face_friction[1x128],cohesion[1x128])->(rows[9x128],limits[3x128],margins[6x128]) */
static int casadi_f14(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f12(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_A(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f14(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_grip_A_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_grip_A_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_grip_A_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_grip_A_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_A_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_A_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_grip_A_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_A_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_A_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_A_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_A_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s18;
    case 1: return casadi_s16;
    case 2: return casadi_s19;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_grip_A_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_A_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* grip_B:(N[3],T[3],friction,face_friction,cohesion)->(rows[9],limits[3],margins[6]) */
static int casadi_f15(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=(a00-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a01+a00);
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a03;
  a02=arg[0]? arg[0][1] : 0;
  a05=arg[3]? arg[3][0] : 0;
  a06=(a02*a05);
  a07=arg[1]? arg[1][1] : 0;
  a06=(a06-a07);
  if (res[0]!=0) res[0][3]=a06;
  a06=(a02*a05);
  a06=(a07+a06);
  if (res[0]!=0) res[0][4]=a06;
  if (res[0]!=0) res[0][5]=a02;
  a06=arg[1]? arg[1][2] : 0;
  a08=(a00-a06);
  a09=arg[0]? arg[0][2] : 0;
  a10=(a09*a04);
  a08=(a08+a10);
  if (res[0]!=0) res[0][6]=a08;
  a08=(a06+a00);
  a10=(a09*a04);
  a08=(a08+a10);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a09;
  a08=0.;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a02*a05);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a09<=a08);
  a10=(!a10);
  a11=(a09*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][2]=a10;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  a01=casadi_fabs(a01);
  a10=(a10-a01);
  if (res[2]!=0) res[2][0]=a10;
  if (res[2]!=0) res[2][1]=a03;
  a05=(a02*a05);
  a07=casadi_fabs(a07);
  a05=(a05-a07);
  if (res[2]!=0) res[2][2]=a05;
  if (res[2]!=0) res[2][3]=a02;
  a08=(a09<=a08);
  a08=(!a08);
  a04=(a09*a04);
  a00=(a00+a04);
  a08=(a08?a00:0);
  a06=casadi_fabs(a06);
  a08=(a08-a06);
  if (res[2]!=0) res[2][4]=a08;
  if (res[2]!=0) res[2][5]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f15(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int grip_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void grip_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void grip_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void grip_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int grip_B_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int grip_B_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real grip_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int grip_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_grip_B:(N[3x4096],T[3x4096],friction[1x4096],face_friction[1x4096],cohesion[1x4096])->(rows[9x4096],limits[3x4096],margins[6x4096]) */
static int casadi_f16(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f16(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_grip_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_grip_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_B_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_B_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_grip_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_grip_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* map128_grip_B:(N[3x128],T[3x128],friction[1x128],face_friction[1x128],cohesion[1x128])->(rows[9x128],limits[3x128],margins[6x128]) */
static int casadi_f17(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f15(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_B(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f17(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_grip_B_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_grip_B_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_grip_B_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_grip_B_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_B_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_B_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_grip_B_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_B_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_B_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_B_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_B_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s18;
    case 1: return casadi_s16;
    case 2: return casadi_s19;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_grip_B_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_B_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* grip_C:(N[3],T[3],friction,face_friction,cohesion)->(rows[9],limits[3],margins[6]) */
static int casadi_f18(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=(a00-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[2]? arg[2][0] : 0;
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][0]=a02;
  a02=(a01+a00);
  a05=(a03*a04);
  a02=(a02+a05);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a03;
  a02=arg[1]? arg[1][1] : 0;
  a05=(a00-a02);
  a06=arg[0]? arg[0][1] : 0;
  a07=(a06*a04);
  a05=(a05+a07);
  if (res[0]!=0) res[0][3]=a05;
  a05=(a02+a00);
  a07=(a06*a04);
  a05=(a05+a07);
  if (res[0]!=0) res[0][4]=a05;
  if (res[0]!=0) res[0][5]=a06;
  a05=arg[0]? arg[0][2] : 0;
  a07=arg[3]? arg[3][0] : 0;
  a08=(a05*a07);
  a09=arg[1]? arg[1][2] : 0;
  a08=(a08-a09);
  if (res[0]!=0) res[0][6]=a08;
  a08=(a05*a07);
  a08=(a09+a08);
  if (res[0]!=0) res[0][7]=a08;
  if (res[0]!=0) res[0][8]=a05;
  a08=0.;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a06<=a08);
  a10=(!a10);
  a11=(a06*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  if (res[1]!=0) res[1][1]=a10;
  a10=(a05*a07);
  if (res[1]!=0) res[1][2]=a10;
  a10=(a03<=a08);
  a10=(!a10);
  a11=(a03*a04);
  a11=(a00+a11);
  a10=(a10?a11:0);
  a01=casadi_fabs(a01);
  a10=(a10-a01);
  if (res[2]!=0) res[2][0]=a10;
  if (res[2]!=0) res[2][1]=a03;
  a08=(a06<=a08);
  a08=(!a08);
  a04=(a06*a04);
  a00=(a00+a04);
  a08=(a08?a00:0);
  a02=casadi_fabs(a02);
  a08=(a08-a02);
  if (res[2]!=0) res[2][2]=a08;
  if (res[2]!=0) res[2][3]=a06;
  a07=(a05*a07);
  a09=casadi_fabs(a09);
  a07=(a07-a09);
  if (res[2]!=0) res[2][4]=a07;
  if (res[2]!=0) res[2][5]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f18(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int grip_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void grip_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void grip_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void grip_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int grip_C_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int grip_C_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real grip_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* grip_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* grip_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s11;
    case 1: return casadi_s1;
    case 2: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int grip_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int grip_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_grip_C:(N[3x4096],T[3x4096],friction[1x4096],face_friction[1x4096],cohesion[1x4096])->(rows[9x4096],limits[3x4096],margins[6x4096]) */
static int casadi_f19(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f18(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f19(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_grip_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_grip_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_grip_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_C_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_grip_C_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_grip_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_grip_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_grip_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s14;
    case 1: return casadi_s12;
    case 2: return casadi_s15;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_grip_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_grip_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* map128_grip_C:(N[3x128],T[3x128],friction[1x128],face_friction[1x128],cohesion[1x128])->(rows[9x128],limits[3x128],margins[6x128]) */
static int casadi_f20(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f18(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=3;
    if (arg1[1]) arg1[1]+=3;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=9;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=6;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_C(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f20(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_grip_C_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_grip_C_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_grip_C_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_grip_C_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_C_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_grip_C_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_grip_C_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_C_name_in(casadi_int i) {
  switch (i) {
    case 0: return "N";
    case 1: return "T";
    case 2: return "friction";
    case 3: return "face_friction";
    case 4: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_grip_C_name_out(casadi_int i) {
  switch (i) {
    case 0: return "rows";
    case 1: return "limits";
    case 2: return "margins";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_C_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_grip_C_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s18;
    case 1: return casadi_s16;
    case 2: return casadi_s19;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_grip_C_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 12;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_grip_C_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 12*sizeof(casadi_real);
  return 0;
}

/* face_force:(n,t,cos_face,sin_face,sign)->(push,fz) */
static int casadi_f21(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[4]? arg[4][0] : 0;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[3]? arg[3][0] : 0;
  a3=(a1*a2);
  a4=arg[2]? arg[2][0] : 0;
  a5=arg[1]? arg[1][0] : 0;
  a6=(a4*a5);
  a6=(a6*a0);
  a3=(a3+a6);
  a3=(a0*a3);
  a3=(-a3);
  if (res[0]!=0) res[0][0]=a3;
  a4=(a4*a1);
  a2=(a2*a5);
  a2=(a2*a0);
  a4=(a4-a2);
  if (res[1]!=0) res[1][0]=a4;
  return 0;
}

CASADI_SYMBOL_EXPORT int face_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f21(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int face_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void face_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void face_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void face_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int face_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int face_force_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real face_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* face_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "n";
    case 1: return "t";
    case 2: return "cos_face";
    case 3: return "sin_face";
    case 4: return "sign";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* face_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "push";
    case 1: return "fz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* face_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* face_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int face_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int face_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_face_force:(n[1x4096],t[1x4096],cos_face[1x4096],sin_face[1x4096],sign[1x4096])->(push[1x4096],fz[1x4096]) */
static int casadi_f22(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+2;
  for (i=0; i<2; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=1;
    if (arg1[1]) arg1[1]+=1;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=1;
    if (res1[1]) res1[1]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_face_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f22(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_face_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_face_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_face_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_face_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_face_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map4096_face_force_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real map4096_face_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_face_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "n";
    case 1: return "t";
    case 2: return "cos_face";
    case 3: return "sin_face";
    case 4: return "sign";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_face_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "push";
    case 1: return "fz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_face_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s13;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_face_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s13;
    case 1: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_face_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_face_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7*sizeof(casadi_real);
  return 0;
}

/* map128_face_force:(n[1x128],t[1x128],cos_face[1x128],sin_face[1x128],sign[1x128])->(push[1x128],fz[1x128]) */
static int casadi_f23(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+5;
  for (i=0; i<5; ++i) arg1[i]=arg[i];
  res1 = res+2;
  for (i=0; i<2; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f21(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=1;
    if (arg1[1]) arg1[1]+=1;
    if (arg1[2]) arg1[2]+=1;
    if (arg1[3]) arg1[3]+=1;
    if (arg1[4]) arg1[4]+=1;
    if (res1[0]) res1[0]+=1;
    if (res1[1]) res1[1]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_face_force(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f23(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_face_force_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_face_force_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_face_force_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_face_force_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_face_force_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int map128_face_force_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real map128_face_force_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_face_force_name_in(casadi_int i) {
  switch (i) {
    case 0: return "n";
    case 1: return "t";
    case 2: return "cos_face";
    case 3: return "sin_face";
    case 4: return "sign";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_face_force_name_out(casadi_int i) {
  switch (i) {
    case 0: return "push";
    case 1: return "fz";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_face_force_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s17;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_face_force_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s17;
    case 1: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_face_force_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 7;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_face_force_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 7*sizeof(casadi_real);
  return 0;
}

/* pose_rows:(c[5],geom[7],h[3],alpha[3])->(theta[4],psi,status) */
static int casadi_f24(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[0]? arg[0][1] : 0;
  a1=arg[2]? arg[2][0] : 0;
  a2=arg[2]? arg[2][1] : 0;
  a1=(a1-a2);
  a3=arg[1]? arg[1][4] : 0;
  a4=arg[3]? arg[3][0] : 0;
  a5=cos(a4);
  a6=arg[3]? arg[3][1] : 0;
  a7=cos(a6);
  a5=(a5-a7);
  a5=(a3*a5);
  a1=(a1+a5);
  a5=arg[0]? arg[0][0] : 0;
  a1=(a1/a5);
  a5=asin(a1);
  a0=(a0+a5);
  a5=(-a0);
  if (res[0]!=0) res[0][0]=a5;
  a5=arg[1]? arg[1][5] : 0;
  a5=(a0-a5);
  a8=(-a5);
  if (res[0]!=0) res[0][1]=a8;
  a8=arg[0]? arg[0][3] : 0;
  a9=arg[1]? arg[1][1] : 0;
  a5=sin(a5);
  a9=(a9*a5);
  a9=(a9-a2);
  a2=arg[2]? arg[2][2] : 0;
  a9=(a9+a2);
  a2=arg[3]? arg[3][2] : 0;
  a5=cos(a2);
  a7=(a7-a5);
  a3=(a3*a7);
  a9=(a9-a3);
  a3=arg[0]? arg[0][2] : 0;
  a9=(a9/a3);
  a3=asin(a9);
  a7=(a8-a3);
  a5=-3.1415926535897931e+00;
  a7=(a7+a5);
  a5=(-a7);
  if (res[0]!=0) res[0][2]=a5;
  a5=arg[1]? arg[1][6] : 0;
  a7=(a7+a5);
  a7=(-a7);
  if (res[0]!=0) res[0][3]=a7;
  a7=arg[0]? arg[0][4] : 0;
  a3=(a3-a8);
  a7=(a7-a3);
  a7=(a7-a0);
  if (res[1]!=0) res[1][0]=a7;
  a1=casadi_fabs(a1);
  a7=1.;
  a1=(a1<=a7);
  a1=(!a1);
  a1=(a1?a7:0);
  a9=casadi_fabs(a9);
  a9=(a9<=a7);
  a9=(!a9);
  a7=2.;
  a9=(a9?a7:0);
  a1=(a1+a9);
  a4=casadi_fabs(a4);
  a9=1.5707963267948966e+00;
  a4=(a4<=a9);
  a6=casadi_fabs(a6);
  a6=(a6<=a9);
  a4=(a4&&a6);
  a2=casadi_fabs(a2);
  a2=(a2<=a9);
  a4=(a4&&a2);
  a4=(!a4);
  a2=4.;
  a4=(a4?a2:0);
  a1=(a1+a4);
  if (res[2]!=0) res[2][0]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f24(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pose_rows_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pose_rows_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pose_rows_incref(void) {
}

CASADI_SYMBOL_EXPORT void pose_rows_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real pose_rows_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s20;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pose_rows_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_pose_rows:(c[5x4096],geom[7x4096],h[3x4096],alpha[3x4096])->(theta[4x4096],psi[1x4096],status[1x4096]) */
static int casadi_f25(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+4;
  for (i=0; i<4; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=5;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f25(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_pose_rows_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_pose_rows_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_pose_rows_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_pose_rows_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int map4096_pose_rows_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map4096_pose_rows_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_pose_rows_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_pose_rows_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_pose_rows_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s21;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_pose_rows_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 10;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_pose_rows_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 10*sizeof(casadi_real);
  return 0;
}

/* map128_pose_rows:(c[5x128],geom[7x128],h[3x128],alpha[3x128])->(theta[4x128],psi[1x128],status[1x128]) */
static int casadi_f26(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+4;
  for (i=0; i<4; ++i) arg1[i]=arg[i];
  res1 = res+3;
  for (i=0; i<3; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f24(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=5;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_pose_rows(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f26(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_pose_rows_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_pose_rows_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_pose_rows_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_pose_rows_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_pose_rows_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int map128_pose_rows_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real map128_pose_rows_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_pose_rows_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_pose_rows_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_pose_rows_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s24;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_pose_rows_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_pose_rows_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 10;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_pose_rows_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 8*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 10*sizeof(casadi_real);
  return 0;
}

/* pose_rows_consts:(geom[7])->(c[5]) */
static int casadi_f27(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[0]? arg[0][0] : 0;
  a1=arg[0]? arg[0][1] : 0;
  a2=arg[0]? arg[0][5] : 0;
  a3=cos(a2);
  a3=(a1*a3);
  a0=(a0-a3);
  a3=casadi_sq(a0);
  a2=sin(a2);
  a4=casadi_sq(a2);
  a5=casadi_sq(a1);
  a4=(a4*a5);
  a3=(a3+a4);
  a3=sqrt(a3);
  if (res[0]!=0) res[0][0]=a3;
  a2=(a2*a1);
  a2=(-a2);
  a2=atan2(a2,a0);
  if (res[0]!=0) res[0][1]=a2;
  a2=arg[0]? arg[0][2] : 0;
  a0=arg[0]? arg[0][3] : 0;
  a1=arg[0]? arg[0][6] : 0;
  a3=cos(a1);
  a3=(a0*a3);
  a2=(a2-a3);
  a3=casadi_sq(a2);
  a4=sin(a1);
  a5=casadi_sq(a4);
  a6=casadi_sq(a0);
  a5=(a5*a6);
  a3=(a3+a5);
  a3=sqrt(a3);
  if (res[0]!=0) res[0][2]=a3;
  a4=(a4*a0);
  a4=atan2(a4,a2);
  if (res[0]!=0) res[0][3]=a4;
  a4=-3.1415926535897931e+00;
  a1=(a1+a4);
  if (res[0]!=0) res[0][4]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f27(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int pose_rows_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void pose_rows_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void pose_rows_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void pose_rows_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_consts_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int pose_rows_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real pose_rows_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* pose_rows_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* pose_rows_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s20;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int pose_rows_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int pose_rows_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_centre:(c[11],geom[7],h[3],alpha[3],loads[3],spring[3])->(theta[4],psi,M_k,Z[3],status) */
static int casadi_f28(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[2]? arg[2][1] : 0;
  a01=(a01-a02);
  a03=arg[1]? arg[1][4] : 0;
  a04=arg[3]? arg[3][0] : 0;
  a05=cos(a04);
  a06=arg[3]? arg[3][1] : 0;
  a07=cos(a06);
  a05=(a05-a07);
  a05=(a03*a05);
  a01=(a01+a05);
  a05=arg[0]? arg[0][0] : 0;
  a01=(a01/a05);
  a05=asin(a01);
  a00=(a00+a05);
  a05=(-a00);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[1]? arg[1][5] : 0;
  a08=(a00-a05);
  a09=(-a08);
  if (res[0]!=0) res[0][1]=a09;
  a09=arg[0]? arg[0][3] : 0;
  a10=arg[1]? arg[1][1] : 0;
  a08=sin(a08);
  a08=(a10*a08);
  a08=(a08-a02);
  a02=arg[2]? arg[2][2] : 0;
  a08=(a08+a02);
  a02=arg[3]? arg[3][2] : 0;
  a11=cos(a02);
  a07=(a07-a11);
  a03=(a03*a07);
  a08=(a08-a03);
  a03=arg[0]? arg[0][2] : 0;
  a08=(a08/a03);
  a03=asin(a08);
  a07=(a09-a03);
  a11=-3.1415926535897931e+00;
  a07=(a07+a11);
  a11=(-a07);
  if (res[0]!=0) res[0][2]=a11;
  a11=arg[1]? arg[1][6] : 0;
  a11=(a07+a11);
  a12=(-a11);
  if (res[0]!=0) res[0][3]=a12;
  a12=arg[0]? arg[0][4] : 0;
  a03=(a03-a09);
  a12=(a12-a03);
  a12=(a12-a00);
  if (res[1]!=0) res[1][0]=a12;
  a03=arg[0]? arg[0][7] : 0;
  a09=0.;
  a13=arg[5]? arg[5][0] : 0;
  a14=arg[0]? arg[0][6] : 0;
  a15=arg[0]? arg[0][5] : 0;
  a12=(a12-a15);
  a15=arg[5]? arg[5][1] : 0;
  a12=(a12*a15);
  a14=(a14?a12:0);
  a13=(a13+a14);
  a14=casadi_fmax(a09,a13);
  a03=(a03?a14:0);
  a14=arg[0]? arg[0][8] : 0;
  a14=(a14?a13:0);
  a03=(a03+a14);
  if (res[2]!=0) res[2][0]=a03;
  a11=cos(a11);
  a14=arg[1]? arg[1][3] : 0;
  a13=(a11*a14);
  a12=(a13*a03);
  a15=arg[1]? arg[1][0] : 0;
  a16=cos(a00);
  a15=(a15*a16);
  a16=arg[1]? arg[1][2] : 0;
  a07=cos(a07);
  a16=(a16*a07);
  a07=arg[4]? arg[4][1] : 0;
  a17=(a16*a07);
  a18=(a15*a17);
  a19=(a13*a07);
  a05=(a05-a00);
  a05=cos(a05);
  a10=(a10*a05);
  a05=(a19*a10);
  a18=(a18+a05);
  a19=(a15*a19);
  a18=(a18-a19);
  a19=(a17*a10);
  a18=(a18-a19);
  a19=(a12+a18);
  a05=(a16*a03);
  a19=(a19-a05);
  a00=arg[0]? arg[0][9] : 0;
  a20=(a00*a10);
  a19=(a19+a20);
  a20=(a10*a03);
  a19=(a19+a20);
  a20=(a16*a10);
  a21=arg[4]? arg[4][0] : 0;
  a22=(a20*a21);
  a19=(a19-a22);
  a22=(a15*a16);
  a20=(a22-a20);
  a10=(a13*a10);
  a20=(a20+a10);
  a10=(a13*a15);
  a20=(a20-a10);
  a19=(a19/a20);
  if (res[3]!=0) res[3][0]=a19;
  a05=(a05+a18);
  a05=(a05-a12);
  a22=(a22*a21);
  a05=(a05+a22);
  a22=(a15*a00);
  a05=(a05-a22);
  a15=(a15*a03);
  a05=(a05-a15);
  a05=(a05/a20);
  if (res[3]!=0) res[3][1]=a05;
  a21=(a11*a21);
  a21=(a21*a14);
  a00=(a00+a17);
  a00=(a00+a03);
  a21=(a21-a00);
  a11=(a11*a07);
  a11=(a11*a14);
  a21=(a21+a11);
  a13=(a13-a16);
  a21=(a21/a13);
  if (res[3]!=0) res[3][2]=a21;
  a01=casadi_fabs(a01);
  a13=1.;
  a01=(a01<=a13);
  a01=(!a01);
  a01=(a01?a13:0);
  a08=casadi_fabs(a08);
  a08=(a08<=a13);
  a08=(!a08);
  a13=2.;
  a08=(a08?a13:0);
  a01=(a01+a08);
  a04=casadi_fabs(a04);
  a08=1.5707963267948966e+00;
  a04=(a04<=a08);
  a06=casadi_fabs(a06);
  a06=(a06<=a08);
  a04=(a04&&a06);
  a02=casadi_fabs(a02);
  a02=(a02<=a08);
  a04=(a04&&a02);
  a04=(!a04);
  a02=4.;
  a04=(a04?a02:0);
  a01=(a01+a04);
  a04=8.;
  a19=(a19<a09);
  a04=(a04*a19);
  a19=16.;
  a05=(a05<a09);
  a19=(a19*a05);
  a04=(a04+a19);
  a19=32.;
  a21=(a21<a09);
  a19=(a19*a21);
  a04=(a04+a19);
  a01=(a01+a04);
  a04=arg[0]? arg[0][10] : 0;
  a01=(a01+a04);
  if (res[4]!=0) res[4][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f28(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_centre_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s27;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_reactions_rows_centre:(c[11x4096],geom[7x4096],h[3x4096],alpha[3x4096],loads[3x4096],spring[3x4096])->(theta[4x4096],psi[1x4096],M_k[1x4096],Z[3x4096],status[1x4096]) */
static int casadi_f29(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=11;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f29(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_centre_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_centre_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_centre_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_centre_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_centre_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map4096_reactions_rows_centre_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_centre_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_centre_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_centre_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s28;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s12;
    case 4: return casadi_s12;
    case 5: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_centre_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    case 3: return casadi_s12;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 23;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_centre_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 23*sizeof(casadi_real);
  return 0;
}

/* map128_reactions_rows_centre:(c[11x128],geom[7x128],h[3x128],alpha[3x128],loads[3x128],spring[3x128])->(theta[4x128],psi[1x128],M_k[1x128],Z[3x128],status[1x128]) */
static int casadi_f30(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f28(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=11;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f30(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_centre_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_centre_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_centre_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_centre_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_centre_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map128_reactions_rows_centre_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_centre_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_centre_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_centre_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s29;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s16;
    case 4: return casadi_s16;
    case 5: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_centre_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s16;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 23;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_centre_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 23*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_centre_consts:(geom[7],loads[3],spring[3])->(c[11]) */
static int casadi_f31(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=-3.1415926535897931e+00;
  a06=(a04+a08);
  if (res[0]!=0) res[0][4]=a06;
  a08=(a04+a08);
  a06=sin(a02);
  a06=(a06*a01);
  a06=(-a06);
  a07=cos(a02);
  a07=(a01*a07);
  a00=(a00-a07);
  a06=atan2(a06,a00);
  a02=(a06-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a04=sin(a04);
  a00=casadi_sq(a04);
  a07=casadi_sq(a03);
  a00=(a00*a07);
  a02=(a02+a00);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a04=(a04*a03);
  a04=atan2(a04,a05);
  a01=(a01-a04);
  a08=(a08-a01);
  a08=(a08-a06);
  if (res[0]!=0) res[0][5]=a08;
  a06=arg[2]? arg[2][1] : 0;
  a01=0.;
  a04=(a06==a01);
  a04=(!a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[2]? arg[2][2] : 0;
  a04=(a01<a04);
  if (res[0]!=0) res[0][7]=a04;
  a04=(!a04);
  if (res[0]!=0) res[0][8]=a04;
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[1]? arg[1][2] : 0;
  a04=(a04*a05);
  if (res[0]!=0) res[0][9]=a04;
  a04=256.;
  a05=1.;
  a06=(a06==a01);
  a01=(a06?a05:0);
  a06=(!a06);
  a08=casadi_fabs(a08);
  a03=casadi_inf;
  a08=(a08<a03);
  a08=(a08?a05:0);
  a06=(a06?a08:0);
  a01=(a01+a06);
  a05=(a05-a01);
  a04=(a04*a05);
  if (res[0]!=0) res[0][10]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f31(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_centre_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_centre_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_centre_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_centre_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_centre_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s27;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_centre_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_contact:(c[15],geom[7],h[3],alpha[3],loads[3],spring[3])->(theta[4],psi,M_k,Z[3],status) */
static int casadi_f32(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[2]? arg[2][0] : 0;
  a02=arg[2]? arg[2][1] : 0;
  a01=(a01-a02);
  a03=arg[1]? arg[1][4] : 0;
  a04=arg[3]? arg[3][0] : 0;
  a05=cos(a04);
  a06=arg[3]? arg[3][1] : 0;
  a07=cos(a06);
  a05=(a05-a07);
  a05=(a03*a05);
  a01=(a01+a05);
  a05=arg[0]? arg[0][0] : 0;
  a01=(a01/a05);
  a05=asin(a01);
  a00=(a00+a05);
  a05=(-a00);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[1]? arg[1][5] : 0;
  a08=(a00-a05);
  a09=(-a08);
  if (res[0]!=0) res[0][1]=a09;
  a09=arg[0]? arg[0][3] : 0;
  a10=arg[1]? arg[1][1] : 0;
  a08=sin(a08);
  a08=(a10*a08);
  a08=(a08-a02);
  a02=arg[2]? arg[2][2] : 0;
  a08=(a08+a02);
  a02=arg[3]? arg[3][2] : 0;
  a11=cos(a02);
  a07=(a07-a11);
  a07=(a03*a07);
  a08=(a08-a07);
  a07=arg[0]? arg[0][2] : 0;
  a08=(a08/a07);
  a07=asin(a08);
  a11=(a09-a07);
  a12=-3.1415926535897931e+00;
  a11=(a11+a12);
  a12=(-a11);
  if (res[0]!=0) res[0][2]=a12;
  a12=arg[1]? arg[1][6] : 0;
  a12=(a11+a12);
  a13=(-a12);
  if (res[0]!=0) res[0][3]=a13;
  a13=arg[0]? arg[0][4] : 0;
  a07=(a07-a09);
  a13=(a13-a07);
  a13=(a13-a00);
  if (res[1]!=0) res[1][0]=a13;
  a07=arg[0]? arg[0][7] : 0;
  a09=0.;
  a14=arg[5]? arg[5][0] : 0;
  a15=arg[0]? arg[0][6] : 0;
  a16=arg[0]? arg[0][5] : 0;
  a13=(a13-a16);
  a16=arg[5]? arg[5][1] : 0;
  a13=(a13*a16);
  a15=(a15?a13:0);
  a14=(a14+a15);
  a15=casadi_fmax(a09,a14);
  a07=(a07?a15:0);
  a15=arg[0]? arg[0][8] : 0;
  a15=(a15?a14:0);
  a07=(a07+a15);
  if (res[2]!=0) res[2][0]=a07;
  a12=cos(a12);
  a15=arg[1]? arg[1][3] : 0;
  a14=(a12*a15);
  a13=(a14*a07);
  a16=sin(a02);
  a17=(a03*a16);
  a18=(a17*a07);
  a19=(a13+a18);
  a20=arg[1]? arg[1][0] : 0;
  a21=cos(a00);
  a20=(a20*a21);
  a21=arg[1]? arg[1][2] : 0;
  a11=cos(a11);
  a21=(a21*a11);
  a11=arg[4]? arg[4][1] : 0;
  a22=(a21*a11);
  a23=(a20*a22);
  a24=(a14*a11);
  a05=(a05-a00);
  a05=cos(a05);
  a10=(a10*a05);
  a05=(a24*a10);
  a23=(a23+a05);
  a05=(a20*a24);
  a23=(a23-a05);
  a05=(a22*a10);
  a23=(a23-a05);
  a19=(a19+a23);
  a05=(a21*a07);
  a19=(a19-a05);
  a00=(a17*a20);
  a25=(a00*a11);
  a19=(a19-a25);
  a26=(a17*a10);
  a27=(a26*a11);
  a28=(2.*a27);
  a19=(a19+a28);
  a28=arg[4]? arg[4][0] : 0;
  a29=(a26*a28);
  a19=(a19+a29);
  a29=sin(a06);
  a30=(a03*a21);
  a31=(a29*a30);
  a32=(a31*a28);
  a19=(a19+a32);
  a32=arg[0]? arg[0][9] : 0;
  a33=(a32*a10);
  a19=(a19+a33);
  a33=arg[0]? arg[0][10] : 0;
  a34=(a29*a33);
  a35=(a34*a22);
  a19=(a19+a35);
  a35=(a10*a07);
  a19=(a19+a35);
  a35=(a03*a07);
  a36=(a29*a35);
  a19=(a19-a36);
  a36=arg[0]? arg[0][11] : 0;
  a37=(a29*a36);
  a19=(a19-a37);
  a37=(a21*a10);
  a38=(a37*a28);
  a19=(a19-a38);
  a38=arg[0]? arg[0][12] : 0;
  a16=(a16*a38);
  a38=(a29*a16);
  a39=arg[0]? arg[0][13] : 0;
  a40=(a38*a39);
  a19=(a19-a40);
  a40=(a38*a28);
  a19=(a19-a40);
  a34=(a24*a34);
  a19=(a19-a34);
  a26=(a26+a31);
  a31=sin(a04);
  a16=(a16*a31);
  a26=(a26+a16);
  a34=(a20*a21);
  a26=(a26+a34);
  a26=(a26-a00);
  a30=(a30*a31);
  a26=(a26-a30);
  a26=(a26-a37);
  a26=(a26-a38);
  a10=(a14*a10);
  a26=(a26+a10);
  a03=(a14*a03);
  a10=(a31*a03);
  a26=(a26+a10);
  a10=(a14*a20);
  a26=(a26-a10);
  a29=(a29*a03);
  a26=(a26-a29);
  a19=(a19/a26);
  if (res[3]!=0) res[3][0]=a19;
  a05=(a05+a27);
  a05=(a05+a23);
  a05=(a05-a13);
  a05=(a05-a18);
  a18=-2.;
  a18=(a18*a25);
  a05=(a05+a18);
  a39=(a16*a39);
  a05=(a05+a39);
  a16=(a16*a28);
  a05=(a05+a16);
  a35=(a35*a31);
  a05=(a05+a35);
  a36=(a36*a31);
  a05=(a05+a36);
  a31=(a31*a33);
  a24=(a24*a31);
  a05=(a05+a24);
  a34=(a34*a28);
  a05=(a05+a34);
  a00=(a00*a28);
  a05=(a05-a00);
  a30=(a30*a28);
  a05=(a05-a30);
  a30=(a20*a32);
  a05=(a05-a30);
  a20=(a20*a07);
  a05=(a05-a20);
  a31=(a22*a31);
  a05=(a05-a31);
  a05=(a05/a26);
  if (res[3]!=0) res[3][1]=a05;
  a28=(a12*a28);
  a28=(a28*a15);
  a32=(a32+a22);
  a32=(a32+a07);
  a28=(a28-a32);
  a12=(a12*a11);
  a12=(a12*a15);
  a28=(a28+a12);
  a14=(a14+a17);
  a14=(a14-a21);
  a28=(a28/a14);
  if (res[3]!=0) res[3][2]=a28;
  a01=casadi_fabs(a01);
  a14=1.;
  a01=(a01<=a14);
  a01=(!a01);
  a01=(a01?a14:0);
  a08=casadi_fabs(a08);
  a08=(a08<=a14);
  a08=(!a08);
  a14=2.;
  a08=(a08?a14:0);
  a01=(a01+a08);
  a04=casadi_fabs(a04);
  a08=1.5707963267948966e+00;
  a04=(a04<=a08);
  a06=casadi_fabs(a06);
  a06=(a06<=a08);
  a04=(a04&&a06);
  a02=casadi_fabs(a02);
  a02=(a02<=a08);
  a04=(a04&&a02);
  a04=(!a04);
  a02=4.;
  a04=(a04?a02:0);
  a01=(a01+a04);
  a04=8.;
  a19=(a19<a09);
  a04=(a04*a19);
  a19=16.;
  a05=(a05<a09);
  a19=(a19*a05);
  a04=(a04+a19);
  a19=32.;
  a28=(a28<a09);
  a19=(a19*a28);
  a04=(a04+a19);
  a01=(a01+a04);
  a04=arg[0]? arg[0][14] : 0;
  a01=(a01+a04);
  if (res[4]!=0) res[4][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f32(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s30;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s1;
    case 4: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 5*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_reactions_rows_contact:(c[15x4096],geom[7x4096],h[3x4096],alpha[3x4096],loads[3x4096],spring[3x4096])->(theta[4x4096],psi[1x4096],M_k[1x4096],Z[3x4096],status[1x4096]) */
static int casadi_f33(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=15;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f33(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_reactions_rows_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_contact_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_reactions_rows_contact_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map4096_reactions_rows_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_reactions_rows_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_contact_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s31;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s12;
    case 4: return casadi_s12;
    case 5: return casadi_s12;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_reactions_rows_contact_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s13;
    case 2: return casadi_s13;
    case 3: return casadi_s12;
    case 4: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 41;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_reactions_rows_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 41*sizeof(casadi_real);
  return 0;
}

/* map128_reactions_rows_contact:(c[15x128],geom[7x128],h[3x128],alpha[3x128],loads[3x128],spring[3x128])->(theta[4x128],psi[1x128],M_k[1x128],Z[3x128],status[1x128]) */
static int casadi_f34(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+5;
  for (i=0; i<5; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f32(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=15;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=3;
    if (arg1[4]) arg1[4]+=3;
    if (arg1[5]) arg1[5]+=3;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=1;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=3;
    if (res1[4]) res1[4]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f34(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_contact_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_contact_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_reactions_rows_contact_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_contact_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_reactions_rows_contact_n_out(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_real map128_reactions_rows_contact_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_contact_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "h";
    case 3: return "alpha";
    case 4: return "loads";
    case 5: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_reactions_rows_contact_name_out(casadi_int i) {
  switch (i) {
    case 0: return "theta";
    case 1: return "psi";
    case 2: return "M_k";
    case 3: return "Z";
    case 4: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_contact_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s32;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s16;
    case 4: return casadi_s16;
    case 5: return casadi_s16;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_reactions_rows_contact_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s17;
    case 2: return casadi_s17;
    case 3: return casadi_s16;
    case 4: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 10;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 41;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_reactions_rows_contact_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 10*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 41*sizeof(casadi_real);
  return 0;
}

/* reactions_rows_contact_consts:(geom[7],loads[3],spring[3])->(c[15]) */
static int casadi_f35(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][3]=a08;
  a08=-3.1415926535897931e+00;
  a06=(a04+a08);
  if (res[0]!=0) res[0][4]=a06;
  a08=(a04+a08);
  a06=sin(a02);
  a06=(a06*a01);
  a06=(-a06);
  a07=cos(a02);
  a07=(a01*a07);
  a00=(a00-a07);
  a06=atan2(a06,a00);
  a02=(a06-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a04=sin(a04);
  a00=casadi_sq(a04);
  a07=casadi_sq(a03);
  a00=(a00*a07);
  a02=(a02+a00);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a04=(a04*a03);
  a04=atan2(a04,a05);
  a01=(a01-a04);
  a08=(a08-a01);
  a08=(a08-a06);
  if (res[0]!=0) res[0][5]=a08;
  a06=arg[2]? arg[2][1] : 0;
  a01=0.;
  a04=(a06==a01);
  a04=(!a04);
  if (res[0]!=0) res[0][6]=a04;
  a04=arg[2]? arg[2][2] : 0;
  a04=(a01<a04);
  if (res[0]!=0) res[0][7]=a04;
  a04=(!a04);
  if (res[0]!=0) res[0][8]=a04;
  a04=arg[1]? arg[1][0] : 0;
  a05=arg[1]? arg[1][2] : 0;
  a04=(a04*a05);
  if (res[0]!=0) res[0][9]=a04;
  a05=arg[0]? arg[0][4] : 0;
  a03=(2.*a05);
  if (res[0]!=0) res[0][10]=a03;
  a04=(a04*a05);
  if (res[0]!=0) res[0][11]=a04;
  a05=casadi_sq(a05);
  if (res[0]!=0) res[0][12]=a05;
  a05=3.;
  a04=arg[1]? arg[1][1] : 0;
  a05=(a05*a04);
  if (res[0]!=0) res[0][13]=a05;
  a05=256.;
  a04=1.;
  a06=(a06==a01);
  a01=(a06?a04:0);
  a06=(!a06);
  a08=casadi_fabs(a08);
  a03=casadi_inf;
  a08=(a08<a03);
  a08=(a08?a04:0);
  a06=(a06?a08:0);
  a01=(a01+a06);
  a04=(a04-a01);
  a05=(a05*a04);
  if (res[0]!=0) res[0][14]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f35(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void reactions_rows_contact_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int reactions_rows_contact_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real reactions_rows_contact_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* reactions_rows_contact_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* reactions_rows_contact_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s30;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int reactions_rows_contact_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_bogie_forward:(c[49],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f36(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a01=(a00-a01);
  a04=(a01/a00);
  a05=arg[0]? arg[0][0] : 0;
  a06=(a04*a05);
  a07=arg[0]? arg[0][1] : 0;
  a06=(a06*a07);
  a08=arg[0]? arg[0][2] : 0;
  a06=(a06*a08);
  a09=arg[1]? arg[1][1] : 0;
  a06=(a06*a09);
  a10=arg[0]? arg[0][3] : 0;
  a11=(a04*a10);
  a12=arg[0]? arg[0][4] : 0;
  a13=(a04*a12);
  a14=arg[0]? arg[0][5] : 0;
  a14=(a13*a14);
  a11=(a11+a14);
  a06=(a06-a11);
  a06=(a03?a06:0);
  a11=(a04*a08);
  a14=arg[0]? arg[0][7] : 0;
  a15=1.;
  a16=(a02?a15:0);
  a17=casadi_sq(a01);
  a18=arg[0]? arg[0][6] : 0;
  a17=(a17/a18);
  a17=(a15-a17);
  a17=sqrt(a17);
  a17=(a03?a17:0);
  a16=(a16+a17);
  a17=(a16*a00);
  a18=(a14+a17);
  a19=(a04*a18);
  a19=(a03?a19:0);
  a20=arg[0]? arg[0][8] : 0;
  a21=(a03?a01:0);
  a21=(a20+a21);
  a22=(a16*a21);
  a19=(a19-a22);
  a19=(a11*a19);
  a19=(-a19);
  a19=(a03?a19:0);
  a22=(a16*a08);
  a21=(a04*a21);
  a21=(a03?a21:0);
  a23=(a16*a12);
  a21=(a21-a23);
  a18=(a16*a18);
  a21=(a21+a18);
  a21=(a22*a21);
  a19=(a19-a21);
  a21=casadi_sq(a04);
  a05=(a05*a21);
  a05=(a05*a08);
  a05=(a05*a09);
  a05=(a03?a05:0);
  a05=(a03?a05:0);
  a19=(a19+a05);
  a05=(a06/a19);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][9] : 0;
  a09=(a21*a14);
  a18=(a03?a09:0);
  a18=(a03?a18:0);
  a24=casadi_sq(a16);
  a25=(a24*a14);
  a18=(a18+a25);
  a26=(a16*a24);
  a26=(a00*a26);
  a18=(a18+a26);
  a27=(a21*a17);
  a28=(a03?a27:0);
  a28=(a03?a28:0);
  a18=(a18+a28);
  a28=(a05*a18);
  a29=arg[0]? arg[0][12] : 0;
  a30=arg[0]? arg[0][10] : 0;
  a31=(a21*a30);
  a32=(a03?a31:0);
  a32=(a03?a32:0);
  a33=(a24*a30);
  a32=(a32+a33);
  a34=arg[0]? arg[0][11] : 0;
  a35=(a21*a34);
  a36=(-a35);
  a36=(a03?a36:0);
  a36=(a03?a36:0);
  a32=(a32+a36);
  a36=(a24*a34);
  a32=(a32-a36);
  a29=(a29*a32);
  a28=(a28+a29);
  a29=(a31*a14);
  a37=(a35*a17);
  a29=(a29-a37);
  a29=(a03?a29:0);
  a29=(a03?a29:0);
  a37=(a33*a14);
  a29=(a29+a37);
  a37=(a26*a34);
  a29=(a29-a37);
  a37=(a35*a14);
  a37=(-a37);
  a37=(a03?a37:0);
  a37=(a03?a37:0);
  a29=(a29+a37);
  a37=(a36*a14);
  a29=(a29-a37);
  a17=(a31*a17);
  a17=(a03?a17:0);
  a17=(a03?a17:0);
  a29=(a29+a17);
  a17=(a26*a30);
  a29=(a29+a17);
  a29=(a07*a29);
  a28=(a28-a29);
  a29=(a28/a19);
  if (res[0]!=0) res[0][1]=a29;
  a27=(-a27);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a27=(a27-a26);
  a09=(-a09);
  a09=(a03?a09:0);
  a09=(a03?a09:0);
  a27=(a27+a09);
  a27=(a27-a25);
  a25=(a21*a12);
  a25=(a03?a25:0);
  a25=(a03?a25:0);
  a27=(a27+a25);
  a24=(a24*a12);
  a27=(a27+a24);
  a24=(a05*a27);
  a12=(a24/a19);
  if (res[0]!=0) res[0][2]=a12;
  a07=(a07*a23);
  a07=(a07*a08);
  a10=(a16*a10);
  a05=(a23*a05);
  a10=(a10+a05);
  a07=(a07-a10);
  a10=(a07/a19);
  if (res[0]!=0) res[0][3]=a10;
  a11=(a13-a11);
  a11=(-a11);
  a11=(a03?a11:0);
  a10=(a11/a19);
  if (res[1]!=0) res[1][0]=a10;
  a10=(a18-a32);
  a05=(a10/a19);
  if (res[1]!=0) res[1][1]=a05;
  a05=(a27/a19);
  if (res[1]!=0) res[1][2]=a05;
  a22=(a22-a23);
  a05=(a22/a19);
  if (res[1]!=0) res[1][3]=a05;
  a05=0.;
  if (res[1]!=0) res[1][4]=a05;
  if (res[1]!=0) res[1][5]=a05;
  if (res[1]!=0) res[1][6]=a05;
  if (res[1]!=0) res[1][7]=a05;
  a08=arg[0]? arg[0][13] : 0;
  a12=(a04*a08);
  a12=(a03?a12:0);
  a25=(a04*a20);
  a09=(a25*a30);
  a09=(a03?a09:0);
  a26=(a16*a14);
  a29=(a26*a34);
  a09=(a09-a29);
  a29=(a31*a00);
  a29=(a03?a29:0);
  a29=(a03?a29:0);
  a09=(a09+a29);
  a29=(a33*a00);
  a09=(a09+a29);
  a29=(a23*a30);
  a09=(a09-a29);
  a26=(a26*a30);
  a09=(a09+a26);
  a26=(a35*a00);
  a26=(-a26);
  a26=(a03?a26:0);
  a26=(a03?a26:0);
  a09=(a09+a26);
  a26=(a36*a00);
  a09=(a09-a26);
  a25=(a25*a34);
  a25=(-a25);
  a25=(a03?a25:0);
  a09=(a09+a25);
  a25=(a23*a34);
  a09=(a09+a25);
  a12=(a12-a09);
  a25=(a12/a19);
  if (res[1]!=0) res[1][8]=a25;
  a31=(a20*a31);
  a31=(a03?a31:0);
  a31=(a03?a31:0);
  a25=(a20*a33);
  a31=(a31+a25);
  a33=(a33*a01);
  a33=(a03?a33:0);
  a31=(a31+a33);
  a21=(a04*a21);
  a21=(a00*a21);
  a33=(a21*a30);
  a33=(a03?a33:0);
  a33=(a03?a33:0);
  a33=(a03?a33:0);
  a31=(a31+a33);
  a35=(a35*a20);
  a35=(-a35);
  a35=(a03?a35:0);
  a35=(a03?a35:0);
  a31=(a31+a35);
  a35=(a36*a20);
  a31=(a31-a35);
  a36=(a36*a01);
  a36=(-a36);
  a36=(a03?a36:0);
  a31=(a31+a36);
  a21=(a34*a21);
  a21=(-a21);
  a21=(a03?a21:0);
  a21=(a03?a21:0);
  a21=(a03?a21:0);
  a31=(a31+a21);
  a21=arg[0]? arg[0][14] : 0;
  a32=(a32*a21);
  a32=(a31-a32);
  a21=(a32/a19);
  if (res[1]!=0) res[1][9]=a21;
  if (res[1]!=0) res[1][10]=a05;
  a21=(a13*a34);
  a14=(a04*a14);
  a36=(a14*a30);
  a21=(a21+a36);
  a21=(a03?a21:0);
  a20=(a16*a20);
  a36=(a20*a30);
  a21=(a21-a36);
  a30=(a13*a30);
  a30=(-a30);
  a30=(a03?a30:0);
  a21=(a21+a30);
  a14=(a34*a14);
  a14=(-a14);
  a14=(a03?a14:0);
  a21=(a21+a14);
  a34=(a34*a20);
  a21=(a21+a34);
  a16=(a16*a08);
  a16=(a21+a16);
  a08=(a16/a19);
  if (res[1]!=0) res[1][11]=a08;
  a08=arg[0]? arg[0][15] : 0;
  a13=(a13*a08);
  a13=(a03?a13:0);
  a13=(a13-a09);
  a09=(a13/a19);
  if (res[1]!=0) res[1][12]=a09;
  a18=(a18*a08);
  a31=(a31-a18);
  a18=(a31/a19);
  if (res[1]!=0) res[1][13]=a18;
  a18=(a27*a08);
  a09=(a18/a19);
  a09=(-a09);
  if (res[1]!=0) res[1][14]=a09;
  a23=(a23*a08);
  a21=(a21+a23);
  a23=(a21/a19);
  if (res[1]!=0) res[1][15]=a23;
  a23=arg[0]? arg[0][17] : 0;
  a08=arg[5]? arg[5][0] : 0;
  a09=arg[0]? arg[0][16] : 0;
  a08=(a08+a09);
  a09=casadi_fmax(a05,a08);
  a23=(a23?a09:0);
  a09=arg[0]? arg[0][18] : 0;
  a09=(a09?a08:0);
  a23=(a23+a09);
  if (res[2]!=0) res[2][0]=a23;
  a09=-1.5707963267948966e+00;
  a02=(a02?a09:0);
  a04=acos(a04);
  a04=(-a04);
  a03=(a03?a04:0);
  a02=(a02+a03);
  if (res[3]!=0) res[3][0]=a02;
  a03=arg[0]? arg[0][19] : 0;
  if (res[4]!=0) res[4][0]=a03;
  a03=arg[0]? arg[0][20] : 0;
  if (res[4]!=0) res[4][1]=a03;
  a03=arg[0]? arg[0][21] : 0;
  if (res[4]!=0) res[4][2]=a03;
  a03=arg[0]? arg[0][22] : 0;
  if (res[4]!=0) res[4][3]=a03;
  a03=arg[0]? arg[0][23] : 0;
  if (res[5]!=0) res[5][0]=a03;
  if (res[6]!=0) res[6][0]=a05;
  if (res[6]!=0) res[6][1]=a00;
  a03=arg[0]? arg[0][24] : 0;
  if (res[6]!=0) res[6][2]=a03;
  a03=arg[0]? arg[0][25] : 0;
  if (res[6]!=0) res[6][3]=a03;
  a03=arg[0]? arg[0][26] : 0;
  if (res[6]!=0) res[6][4]=a03;
  a03=arg[0]? arg[0][27] : 0;
  if (res[6]!=0) res[6][5]=a03;
  a03=arg[0]? arg[0][28] : 0;
  if (res[6]!=0) res[6][6]=a03;
  a03=arg[0]? arg[0][29] : 0;
  if (res[6]!=0) res[6][7]=a03;
  a03=arg[0]? arg[0][30] : 0;
  if (res[6]!=0) res[6][8]=a03;
  a03=arg[0]? arg[0][31] : 0;
  if (res[6]!=0) res[6][9]=a03;
  a03=arg[0]? arg[0][32] : 0;
  if (res[7]!=0) res[7][0]=a03;
  a03=arg[0]? arg[0][33] : 0;
  if (res[7]!=0) res[7][1]=a03;
  a03=sin(a02);
  a04=(-a03);
  if (res[8]!=0) res[8][0]=a04;
  a02=cos(a02);
  if (res[8]!=0) res[8][1]=a02;
  a09=(a02*a00);
  a08=arg[0]? arg[0][34] : 0;
  a09=(a09+a08);
  a08=(a03*a09);
  a34=arg[0]? arg[0][35] : 0;
  a00=(a03*a00);
  a34=(a34-a00);
  a00=(a02*a34);
  a08=(a08+a00);
  a08=(-a08);
  if (res[8]!=0) res[8][2]=a08;
  if (res[8]!=0) res[8][3]=a05;
  if (res[8]!=0) res[8][4]=a05;
  if (res[8]!=0) res[8][5]=a15;
  a08=arg[0]? arg[0][36] : 0;
  if (res[8]!=0) res[8][6]=a08;
  if (res[8]!=0) res[8][7]=a05;
  if (res[8]!=0) res[8][8]=a05;
  if (res[8]!=0) res[8][9]=a15;
  if (res[8]!=0) res[8][10]=a05;
  a08=arg[0]? arg[0][37] : 0;
  if (res[8]!=0) res[8][11]=a08;
  a08=(-a02);
  if (res[8]!=0) res[8][12]=a08;
  if (res[8]!=0) res[8][13]=a04;
  a03=(a03*a34);
  a02=(a02*a09);
  a03=(a03-a02);
  if (res[8]!=0) res[8][14]=a03;
  if (res[8]!=0) res[8][15]=a05;
  a03=-1.;
  if (res[8]!=0) res[8][16]=a03;
  if (res[8]!=0) res[8][17]=a05;
  a02=arg[0]? arg[0][38] : 0;
  if (res[8]!=0) res[8][18]=a02;
  if (res[8]!=0) res[8][19]=a05;
  if (res[8]!=0) res[8][20]=a03;
  if (res[8]!=0) res[8][21]=a05;
  if (res[8]!=0) res[8][22]=a05;
  a03=arg[0]? arg[0][39] : 0;
  if (res[8]!=0) res[8][23]=a03;
  if (res[9]!=0) res[9][0]=a05;
  a03=arg[0]? arg[0][40] : 0;
  if (res[9]!=0) res[9][1]=a03;
  a03=arg[0]? arg[0][41] : 0;
  a03=(a23-a03);
  a02=arg[0]? arg[0][42] : 0;
  a03=(a03-a02);
  if (res[9]!=0) res[9][2]=a03;
  a03=arg[0]? arg[0][45] : 0;
  a02=arg[0]? arg[0][43] : 0;
  a23=(a23+a02);
  a02=arg[0]? arg[0][44] : 0;
  a23=(a23+a02);
  a03=(a03-a23);
  if (res[9]!=0) res[9][3]=a03;
  if (res[10]!=0) res[10][0]=a05;
  a03=arg[0]? arg[0][46] : 0;
  if (res[10]!=0) res[10][1]=a03;
  if (res[11]!=0) res[11][0]=a15;
  if (res[11]!=0) res[11][1]=a15;
  a03=arg[0]? arg[0][47] : 0;
  a23=128.;
  a05=(a19!=a05);
  a19=casadi_fabs(a19);
  a02=casadi_inf;
  a19=(a19<a02);
  a21=casadi_fabs(a21);
  a21=(a21<a02);
  a18=casadi_fabs(a18);
  a18=(a18<a02);
  a31=casadi_fabs(a31);
  a31=(a31<a02);
  a13=casadi_fabs(a13);
  a13=(a13<a02);
  a16=casadi_fabs(a16);
  a16=(a16<a02);
  a32=casadi_fabs(a32);
  a32=(a32<a02);
  a12=casadi_fabs(a12);
  a12=(a12<a02);
  a22=casadi_fabs(a22);
  a22=(a22<a02);
  a27=casadi_fabs(a27);
  a27=(a27<a02);
  a10=casadi_fabs(a10);
  a10=(a10<a02);
  a11=casadi_fabs(a11);
  a11=(a11<a02);
  a07=casadi_fabs(a07);
  a07=(a07<a02);
  a24=casadi_fabs(a24);
  a24=(a24<a02);
  a28=casadi_fabs(a28);
  a28=(a28<a02);
  a06=casadi_fabs(a06);
  a06=(a06<a02);
  a06=(a06?a15:0);
  a28=(a28?a06:0);
  a24=(a24?a28:0);
  a07=(a07?a24:0);
  a11=(a11?a07:0);
  a10=(a10?a11:0);
  a27=(a27?a10:0);
  a22=(a22?a27:0);
  a12=(a12?a22:0);
  a32=(a32?a12:0);
  a16=(a16?a32:0);
  a13=(a13?a16:0);
  a31=(a31?a13:0);
  a18=(a18?a31:0);
  a21=(a21?a18:0);
  a19=(a19?a21:0);
  a05=(a05?a19:0);
  a15=(a15-a05);
  a23=(a23*a15);
  a03=(a03+a23);
  a23=arg[0]? arg[0][48] : 0;
  a03=(a03+a23);
  if (res[12]!=0) res[12][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f36(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_A_bogie_forward:(c[49x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f37(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=49;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f37(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s34;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_A_bogie_forward:(c[49x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f38(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f36(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=49;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f38(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s39;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 38;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 38*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_bogie_forward_consts:(geom[7],loads[3],spring[2])->(c[49]) */
static int casadi_f39(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a01=(a01*a02);
  a01=(-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a00);
  a04=(a02*a04);
  a04=(a03-a04);
  a01=atan2(a01,a04);
  a04=(a00-a01);
  a05=cos(a04);
  if (res[0]!=0) res[0][0]=a05;
  a06=arg[1]? arg[1][0] : 0;
  a07=3.;
  a08=arg[1]? arg[1][1] : 0;
  a09=(a07*a08);
  a09=(a06+a09);
  if (res[0]!=0) res[0][1]=a09;
  a09=arg[0]? arg[0][2] : 0;
  a10=arg[0]? arg[0][6] : 0;
  a11=sin(a10);
  a12=arg[0]? arg[0][3] : 0;
  a13=(a11*a12);
  a14=cos(a10);
  a14=(a12*a14);
  a14=(a09-a14);
  a13=atan2(a13,a14);
  a15=(a01-a00);
  a16=sin(a15);
  a16=(a02*a16);
  a14=casadi_sq(a14);
  a11=casadi_sq(a11);
  a17=casadi_sq(a12);
  a11=(a11*a17);
  a14=(a14+a11);
  a14=sqrt(a14);
  a14=(a16/a14);
  a11=asin(a14);
  a17=(a13-a11);
  a18=-3.1415926535897931e+00;
  a17=(a17+a18);
  a19=cos(a17);
  a19=(a09*a19);
  a20=(a17+a10);
  a21=cos(a20);
  a21=(a12*a21);
  a22=(a19-a21);
  if (res[0]!=0) res[0][2]=a22;
  a23=cos(a01);
  a23=(a03*a23);
  a24=(a23*a08);
  a05=(a05*a02);
  a25=(a05*a08);
  a24=(a24+a25);
  a25=(a22*a24);
  if (res[0]!=0) res[0][3]=a25;
  if (res[0]!=0) res[0][4]=a05;
  a05=arg[1]? arg[1][2] : 0;
  a25=(a06*a05);
  a26=(a21*a06);
  a25=(a25-a26);
  a26=(a22*a08);
  a26=(a25+a26);
  if (res[0]!=0) res[0][5]=a26;
  a26=arg[0]? arg[0][4] : 0;
  a27=casadi_sq(a26);
  if (res[0]!=0) res[0][6]=a27;
  if (res[0]!=0) res[0][7]=a23;
  a23=(-a01);
  a27=sin(a23);
  a27=(a03*a27);
  if (res[0]!=0) res[0][8]=a27;
  a27=(a22*a08);
  a25=(a25+a27);
  if (res[0]!=0) res[0][9]=a25;
  if (res[0]!=0) res[0][10]=a19;
  if (res[0]!=0) res[0][11]=a21;
  if (res[0]!=0) res[0][12]=a24;
  a04=sin(a04);
  a04=(a02*a04);
  a04=(a26+a04);
  a22=(a22*a04);
  if (res[0]!=0) res[0][13]=a22;
  if (res[0]!=0) res[0][14]=a04;
  a04=(-a17);
  a04=sin(a04);
  a04=(a09*a04);
  a04=(a26+a04);
  a22=(-a20);
  a24=sin(a22);
  a24=(a12*a24);
  a04=(a04-a24);
  if (res[0]!=0) res[0][15]=a04;
  a04=arg[2]? arg[2][0] : 0;
  a24=0.;
  a21=(a04==a24);
  a21=(!a21);
  a19=(a10+a18);
  a25=asin(a14);
  a27=(a25-a13);
  a19=(a19-a27);
  a19=(a19-a01);
  a18=(a10+a18);
  a28=sin(a00);
  a28=(a28*a02);
  a28=(-a28);
  a29=cos(a00);
  a29=(a02*a29);
  a29=(a03-a29);
  a28=atan2(a28,a29);
  a29=(a28-a00);
  a29=sin(a29);
  a29=(a02*a29);
  a30=cos(a10);
  a30=(a12*a30);
  a30=(a09-a30);
  a31=casadi_sq(a30);
  a32=sin(a10);
  a33=casadi_sq(a32);
  a34=casadi_sq(a12);
  a33=(a33*a34);
  a31=(a31+a33);
  a31=sqrt(a31);
  a29=(a29/a31);
  a29=asin(a29);
  a32=(a32*a12);
  a32=atan2(a32,a30);
  a29=(a29-a32);
  a18=(a18-a29);
  a18=(a18-a28);
  a28=(a19-a18);
  a28=(a28*a04);
  a21=(a21?a28:0);
  if (res[0]!=0) res[0][16]=a21;
  a21=arg[2]? arg[2][1] : 0;
  a21=(a24<a21);
  if (res[0]!=0) res[0][17]=a21;
  a21=(!a21);
  if (res[0]!=0) res[0][18]=a21;
  if (res[0]!=0) res[0][19]=a23;
  a21=(-a15);
  if (res[0]!=0) res[0][20]=a21;
  a21=(-a17);
  if (res[0]!=0) res[0][21]=a21;
  if (res[0]!=0) res[0][22]=a22;
  if (res[0]!=0) res[0][23]=a19;
  a19=cos(a01);
  a19=(a03*a19);
  a15=cos(a15);
  a15=(a02*a15);
  a15=(a19-a15);
  if (res[0]!=0) res[0][24]=a15;
  a15=sin(a01);
  a15=(a03*a15);
  a15=(a26-a15);
  a16=(a16+a15);
  if (res[0]!=0) res[0][25]=a16;
  a13=(a13+a10);
  a25=(a13-a25);
  a10=cos(a25);
  a10=(a12*a10);
  a10=(a19-a10);
  a16=cos(a27);
  a16=(a09*a16);
  a16=(a10+a16);
  if (res[0]!=0) res[0][26]=a16;
  a25=sin(a25);
  a25=(a12*a25);
  a25=(a15+a25);
  a27=sin(a27);
  a27=(a09*a27);
  a27=(a25+a27);
  if (res[0]!=0) res[0][27]=a27;
  if (res[0]!=0) res[0][28]=a10;
  if (res[0]!=0) res[0][29]=a25;
  if (res[0]!=0) res[0][30]=a19;
  if (res[0]!=0) res[0][31]=a15;
  a15=3.1415926535897931e+00;
  a15=(a15-a01);
  if (res[0]!=0) res[0][32]=a15;
  a11=(a11+a13);
  a11=(-a11);
  if (res[0]!=0) res[0][33]=a11;
  a23=sin(a23);
  a23=(a03*a23);
  if (res[0]!=0) res[0][34]=a23;
  a23=cos(a01);
  a03=(a03*a23);
  if (res[0]!=0) res[0][35]=a03;
  a00=(a00-a01);
  a01=cos(a00);
  a01=(a02*a01);
  a23=(-a01);
  if (res[0]!=0) res[0][36]=a23;
  a20=cos(a20);
  a23=(a20*a12);
  a11=cos(a17);
  a11=(a09*a11);
  a13=(a23-a11);
  if (res[0]!=0) res[0][37]=a13;
  a00=sin(a00);
  a02=(a02*a00);
  a02=(a26+a02);
  a02=(-a02);
  if (res[0]!=0) res[0][38]=a02;
  a17=(-a17);
  a17=sin(a17);
  a09=(a09*a17);
  a26=(a26+a09);
  a22=sin(a22);
  a22=(a12*a22);
  a26=(a26-a22);
  a26=(-a26);
  if (res[0]!=0) res[0][39]=a26;
  a07=(a07*a08);
  a07=(a06+a07);
  if (res[0]!=0) res[0][40]=a07;
  a01=(a01*a08);
  if (res[0]!=0) res[0][41]=a01;
  a03=(a03*a08);
  if (res[0]!=0) res[0][42]=a03;
  a05=(a06*a05);
  if (res[0]!=0) res[0][43]=a05;
  a11=(a11-a23);
  a08=(a08*a11);
  if (res[0]!=0) res[0][44]=a08;
  a20=(a20*a06);
  a20=(a20*a12);
  if (res[0]!=0) res[0][45]=a20;
  a20=(-a14);
  if (res[0]!=0) res[0][46]=a20;
  a14=casadi_fabs(a14);
  a20=1.;
  a14=(a14<=a20);
  a14=(!a14);
  a12=2.;
  a14=(a14?a12:0);
  if (res[0]!=0) res[0][47]=a14;
  a14=256.;
  a04=(a04==a24);
  a24=(a04?a20:0);
  a04=(!a04);
  a18=casadi_fabs(a18);
  a12=casadi_inf;
  a18=(a18<a12);
  a18=(a18?a20:0);
  a04=(a04?a18:0);
  a24=(a24+a04);
  a20=(a20-a24);
  a14=(a14*a20);
  if (res[0]!=0) res[0][48]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f39(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s9;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_bogie_forward:(c[21],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f40(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[1]? arg[1][4] : 0;
  a02=arg[5]? arg[5][0] : 0;
  a03=(a01<=a02);
  a04=1.;
  a05=(a03?a04:0);
  a03=(!a03);
  a02=(a01-a02);
  a06=casadi_sq(a02);
  a07=arg[0]? arg[0][0] : 0;
  a06=(a06/a07);
  a06=(a04-a06);
  a06=sqrt(a06);
  a06=(a03?a06:0);
  a05=(a05+a06);
  a06=arg[0]? arg[0][1] : 0;
  a07=(a05*a06);
  a08=(a00*a07);
  a09=arg[0]? arg[0][3] : 0;
  a08=(a08*a09);
  a10=arg[0]? arg[0][4] : 0;
  a11=(a05*a10);
  a12=arg[0]? arg[0][5] : 0;
  a13=(a07*a12);
  a11=(a11+a13);
  a08=(a08-a11);
  a11=(a05*a09);
  a13=(a11-a07);
  a14=arg[0]? arg[0][7] : 0;
  a15=0.;
  a16=arg[6]? arg[6][0] : 0;
  a17=arg[0]? arg[0][6] : 0;
  a16=(a16+a17);
  a17=casadi_fmax(a15,a16);
  a14=(a14?a17:0);
  a17=arg[0]? arg[0][8] : 0;
  a17=(a17?a16:0);
  a14=(a14+a17);
  a17=(a13*a14);
  a16=(a02/a01);
  a18=(a16*a06);
  a19=arg[0]? arg[0][9] : 0;
  a20=(a18*a19);
  a21=arg[0]? arg[0][10] : 0;
  a22=(a16*a21);
  a23=arg[0]? arg[0][11] : 0;
  a24=(a22*a23);
  a20=(a20+a24);
  a20=(a03?a20:0);
  a24=arg[0]? arg[0][12] : 0;
  a25=(a05*a24);
  a26=(a25*a23);
  a20=(a20-a26);
  a26=(a18*a23);
  a26=(-a26);
  a26=(a03?a26:0);
  a20=(a20+a26);
  a22=(a19*a22);
  a22=(-a22);
  a22=(a03?a22:0);
  a20=(a20+a22);
  a25=(a19*a25);
  a20=(a20+a25);
  a25=arg[0]? arg[0][13] : 0;
  a22=(a05*a25);
  a22=(a20+a22);
  a26=arg[7]? arg[7][1] : 0;
  a27=(a22*a26);
  a17=(a17+a27);
  a27=arg[0]? arg[0][14] : 0;
  a28=(a07*a27);
  a20=(a20+a28);
  a28=arg[7]? arg[7][2] : 0;
  a29=(a20*a28);
  a17=(a17+a29);
  a17=(a08+a17);
  a29=(a16*a09);
  a30=(a05*a01);
  a31=(a21+a30);
  a32=(a16*a31);
  a32=(a03?a32:0);
  a33=(a03?a02:0);
  a33=(a24+a33);
  a34=(a05*a33);
  a32=(a32-a34);
  a32=(a29*a32);
  a32=(-a32);
  a32=(a03?a32:0);
  a33=(a16*a33);
  a33=(a03?a33:0);
  a33=(a33-a07);
  a31=(a05*a31);
  a33=(a33+a31);
  a11=(a11*a33);
  a32=(a32-a11);
  a11=arg[0]? arg[0][15] : 0;
  a33=casadi_sq(a16);
  a31=(a11*a33);
  a31=(a31*a09);
  a34=arg[1]? arg[1][1] : 0;
  a31=(a31*a34);
  a31=(a03?a31:0);
  a31=(a03?a31:0);
  a32=(a32+a31);
  a17=(a17/a32);
  a31=arg[0]? arg[0][19] : 0;
  a35=128.;
  a36=(a32!=a15);
  a37=casadi_fabs(a32);
  a38=casadi_inf;
  a37=(a37<a38);
  a20=casadi_fabs(a20);
  a20=(a20<a38);
  a39=(a33*a30);
  a40=(-a39);
  a40=(a03?a40:0);
  a40=(a03?a40:0);
  a41=casadi_sq(a05);
  a42=(a05*a41);
  a42=(a01*a42);
  a40=(a40-a42);
  a43=(a33*a21);
  a44=(-a43);
  a44=(a03?a44:0);
  a44=(a03?a44:0);
  a40=(a40+a44);
  a44=(a41*a21);
  a40=(a40-a44);
  a45=(a33*a06);
  a45=(a03?a45:0);
  a45=(a03?a45:0);
  a40=(a40+a45);
  a06=(a41*a06);
  a40=(a40+a06);
  a06=(a40*a27);
  a45=casadi_fabs(a06);
  a45=(a45<a38);
  a46=(a33*a23);
  a47=(a24*a46);
  a47=(a03?a47:0);
  a47=(a03?a47:0);
  a48=(a41*a23);
  a49=(a24*a48);
  a47=(a47+a49);
  a49=(a48*a02);
  a49=(a03?a49:0);
  a47=(a47+a49);
  a49=(a16*a33);
  a49=(a01*a49);
  a50=(a49*a23);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a47=(a47+a50);
  a33=(a33*a19);
  a50=(a33*a24);
  a50=(-a50);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a47=(a47+a50);
  a41=(a41*a19);
  a50=(a41*a24);
  a47=(a47-a50);
  a02=(a41*a02);
  a02=(-a02);
  a02=(a03?a02:0);
  a47=(a47+a02);
  a49=(a19*a49);
  a49=(-a49);
  a49=(a03?a49:0);
  a49=(a03?a49:0);
  a49=(a03?a49:0);
  a47=(a47+a49);
  a43=(a03?a43:0);
  a43=(a03?a43:0);
  a43=(a43+a44);
  a43=(a43+a42);
  a39=(a03?a39:0);
  a39=(a03?a39:0);
  a43=(a43+a39);
  a39=(a43*a27);
  a39=(a47-a39);
  a44=casadi_fabs(a39);
  a44=(a44<a38);
  a27=(a18*a27);
  a27=(a03?a27:0);
  a24=(a16*a24);
  a49=(a24*a23);
  a49=(a03?a49:0);
  a02=(a05*a21);
  a50=(a02*a19);
  a49=(a49-a50);
  a50=(a46*a01);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a49=(a49+a50);
  a50=(a48*a01);
  a49=(a49+a50);
  a50=(a07*a23);
  a49=(a49-a50);
  a02=(a02*a23);
  a49=(a49+a02);
  a02=(a33*a01);
  a02=(-a02);
  a02=(a03?a02:0);
  a02=(a03?a02:0);
  a49=(a49+a02);
  a01=(a41*a01);
  a49=(a49-a01);
  a24=(a24*a19);
  a24=(-a24);
  a24=(a03?a24:0);
  a49=(a49+a24);
  a07=(a07*a19);
  a49=(a49+a07);
  a27=(a27-a49);
  a07=casadi_fabs(a27);
  a07=(a07<a38);
  a22=casadi_fabs(a22);
  a22=(a22<a38);
  a24=(a03?a46:0);
  a24=(a03?a24:0);
  a24=(a24+a48);
  a01=(-a33);
  a01=(a03?a01:0);
  a01=(a03?a01:0);
  a24=(a24+a01);
  a24=(a24-a41);
  a01=arg[0]? arg[0][16] : 0;
  a01=(a24*a01);
  a47=(a47-a01);
  a01=casadi_fabs(a47);
  a01=(a01<a38);
  a25=(a16*a25);
  a25=(a03?a25:0);
  a25=(a25-a49);
  a49=casadi_fabs(a25);
  a49=(a49<a38);
  a13=casadi_fabs(a13);
  a13=(a13<a38);
  a02=casadi_fabs(a40);
  a02=(a02<a38);
  a50=(a43-a24);
  a51=casadi_fabs(a50);
  a51=(a51<a38);
  a29=(a18-a29);
  a52=(-a29);
  a52=(a03?a52:0);
  a52=casadi_fabs(a52);
  a52=(a52<a38);
  a08=casadi_fabs(a08);
  a08=(a08<a38);
  a53=(a12*a40);
  a54=casadi_fabs(a53);
  a54=(a54<a38);
  a12=(a12*a43);
  a43=arg[0]? arg[0][17] : 0;
  a43=(a43*a24);
  a12=(a12+a43);
  a43=(a46*a21);
  a24=(a33*a30);
  a43=(a43-a24);
  a43=(a03?a43:0);
  a43=(a03?a43:0);
  a48=(a48*a21);
  a43=(a43+a48);
  a19=(a42*a19);
  a43=(a43-a19);
  a33=(a33*a21);
  a33=(-a33);
  a33=(a03?a33:0);
  a33=(a03?a33:0);
  a43=(a43+a33);
  a41=(a41*a21);
  a43=(a43-a41);
  a46=(a46*a30);
  a46=(a03?a46:0);
  a46=(a03?a46:0);
  a43=(a43+a46);
  a42=(a42*a23);
  a43=(a43+a42);
  a43=(a00*a43);
  a12=(a12-a43);
  a43=casadi_fabs(a12);
  a43=(a43<a38);
  a11=(a16*a11);
  a11=(a11*a00);
  a11=(a11*a09);
  a11=(a11*a34);
  a10=(a16*a10);
  a34=arg[0]? arg[0][18] : 0;
  a18=(a18*a34);
  a10=(a10+a18);
  a11=(a11-a10);
  a11=(a03?a11:0);
  a10=casadi_fabs(a11);
  a10=(a10<a38);
  a10=(a10?a04:0);
  a43=(a43?a10:0);
  a54=(a54?a43:0);
  a08=(a08?a54:0);
  a52=(a52?a08:0);
  a51=(a51?a52:0);
  a02=(a02?a51:0);
  a13=(a13?a02:0);
  a49=(a49?a13:0);
  a01=(a01?a49:0);
  a22=(a22?a01:0);
  a07=(a07?a22:0);
  a44=(a44?a07:0);
  a45=(a45?a44:0);
  a20=(a20?a45:0);
  a37=(a37?a20:0);
  a36=(a36?a37:0);
  a04=(a04-a36);
  a35=(a35*a04);
  a31=(a31+a35);
  a35=arg[0]? arg[0][20] : 0;
  a31=(a31+a35);
  a35=(a31==a15);
  a35=(!a35);
  a04=casadi_nan;
  a35=(a35?a04:0);
  a17=(a17+a35);
  if (res[0]!=0) res[0][0]=a17;
  a04=(a26+a35);
  if (res[0]!=0) res[0][1]=a04;
  a36=(a28+a35);
  if (res[0]!=0) res[0][2]=a36;
  a29=(a29*a14);
  a29=(-a29);
  a29=(a03?a29:0);
  a25=(a25*a26);
  a29=(a29+a25);
  a27=(a27*a28);
  a29=(a29+a27);
  a11=(a11+a29);
  a11=(a11/a32);
  a11=(a11+a35);
  a29=(a16*a11);
  a29=(a03?a29:0);
  a27=(a05*a17);
  a29=(a29+a27);
  if (res[1]!=0) res[1][0]=a29;
  a50=(a50*a14);
  a47=(a47*a26);
  a50=(a50+a47);
  a39=(a39*a28);
  a50=(a50+a39);
  a12=(a12+a50);
  a12=(a12/a32);
  a12=(a12+a35);
  if (res[1]!=0) res[1][1]=a12;
  a40=(a40*a14);
  a06=(a06*a28);
  a40=(a40-a06);
  a53=(a53+a40);
  a53=(a53/a32);
  a53=(a53+a35);
  if (res[1]!=0) res[1][2]=a53;
  a05=(a11*a05);
  a16=(a16*a17);
  a16=(-a16);
  a03=(a03?a16:0);
  a05=(a05+a03);
  if (res[2]!=0) res[2][0]=a05;
  if (res[3]!=0) res[3][0]=a14;
  a14=arg[8]? arg[8][0] : 0;
  a05=(a11*a14);
  a17=casadi_fabs(a17);
  a05=(a05-a17);
  if (res[4]!=0) res[4][0]=a05;
  if (res[4]!=0) res[4][1]=a11;
  a17=(a12<=a15);
  a17=(!a17);
  a03=arg[4]? arg[4][0] : 0;
  a16=(a12*a14);
  a16=(a03+a16);
  a17=(a17?a16:0);
  a04=casadi_fabs(a04);
  a17=(a17-a04);
  if (res[4]!=0) res[4][2]=a17;
  if (res[4]!=0) res[4][3]=a12;
  a15=(a53<=a15);
  a15=(!a15);
  a14=(a53*a14);
  a03=(a03+a14);
  a15=(a15?a03:0);
  a36=casadi_fabs(a36);
  a15=(a15-a36);
  if (res[4]!=0) res[4][4]=a15;
  if (res[4]!=0) res[4][5]=a53;
  a05=casadi_fmin(a05,a11);
  a05=casadi_fmin(a05,a17);
  a05=casadi_fmin(a05,a12);
  a05=casadi_fmin(a05,a15);
  a05=casadi_fmin(a05,a53);
  a05=(a05+a35);
  if (res[5]!=0) res[5][0]=a05;
  if (res[6]!=0) res[6][0]=a31;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f40(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s44;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_A_bogie_forward:(c[21x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f41(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f40(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=21;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f41(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s45;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 55;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 55*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_A_bogie_forward:(c[21x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f42(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f40(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=21;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f42(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s46;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 55;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 55*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[21]) */
static int casadi_f43(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][1] : 0;
  a02=(a02*a03);
  a02=(-a02);
  a04=arg[0]? arg[0][0] : 0;
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a04-a05);
  a02=atan2(a02,a05);
  a05=(a01-a02);
  a06=cos(a05);
  a07=(a06*a03);
  if (res[0]!=0) res[0][1]=a07;
  a08=arg[1]? arg[1][0] : 0;
  a09=3.;
  a10=arg[1]? arg[1][1] : 0;
  a09=(a09*a10);
  a09=(a08+a09);
  if (res[0]!=0) res[0][2]=a09;
  a09=arg[0]? arg[0][2] : 0;
  a11=arg[0]? arg[0][6] : 0;
  a12=sin(a11);
  a13=arg[0]? arg[0][3] : 0;
  a14=(a12*a13);
  a15=cos(a11);
  a15=(a13*a15);
  a15=(a09-a15);
  a14=atan2(a14,a15);
  a16=(a02-a01);
  a16=sin(a16);
  a16=(a03*a16);
  a15=casadi_sq(a15);
  a12=casadi_sq(a12);
  a17=casadi_sq(a13);
  a12=(a12*a17);
  a15=(a15+a12);
  a15=sqrt(a15);
  a16=(a16/a15);
  a15=asin(a16);
  a15=(a14-a15);
  a12=-3.1415926535897931e+00;
  a15=(a15+a12);
  a17=cos(a15);
  a17=(a09*a17);
  a18=(a15+a11);
  a19=cos(a18);
  a19=(a13*a19);
  a20=(a17-a19);
  if (res[0]!=0) res[0][3]=a20;
  a21=cos(a02);
  a21=(a04*a21);
  a22=(a21*a10);
  a07=(a07*a10);
  a22=(a22+a07);
  a07=(a20*a22);
  if (res[0]!=0) res[0][4]=a07;
  a07=arg[1]? arg[1][2] : 0;
  a07=(a08*a07);
  a08=(a19*a08);
  a07=(a07-a08);
  a08=(a20*a10);
  a08=(a07+a08);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[2]? arg[2][0] : 0;
  a23=0.;
  a24=(a08==a23);
  a24=(!a24);
  a25=(a11+a12);
  a26=asin(a16);
  a26=(a26-a14);
  a25=(a25-a26);
  a25=(a25-a02);
  a12=(a11+a12);
  a26=sin(a01);
  a26=(a26*a03);
  a26=(-a26);
  a14=cos(a01);
  a14=(a03*a14);
  a14=(a04-a14);
  a26=atan2(a26,a14);
  a01=(a26-a01);
  a01=sin(a01);
  a01=(a03*a01);
  a14=cos(a11);
  a14=(a13*a14);
  a14=(a09-a14);
  a27=casadi_sq(a14);
  a11=sin(a11);
  a28=casadi_sq(a11);
  a29=casadi_sq(a13);
  a28=(a28*a29);
  a27=(a27+a28);
  a27=sqrt(a27);
  a01=(a01/a27);
  a01=asin(a01);
  a11=(a11*a13);
  a11=atan2(a11,a14);
  a01=(a01-a11);
  a12=(a12-a01);
  a12=(a12-a26);
  a25=(a25-a12);
  a25=(a25*a08);
  a24=(a24?a25:0);
  if (res[0]!=0) res[0][6]=a24;
  a24=arg[2]? arg[2][1] : 0;
  a24=(a23<a24);
  if (res[0]!=0) res[0][7]=a24;
  a24=(!a24);
  if (res[0]!=0) res[0][8]=a24;
  if (res[0]!=0) res[0][9]=a19;
  if (res[0]!=0) res[0][10]=a21;
  if (res[0]!=0) res[0][11]=a17;
  a02=(-a02);
  a02=sin(a02);
  a04=(a04*a02);
  if (res[0]!=0) res[0][12]=a04;
  a05=sin(a05);
  a03=(a03*a05);
  a03=(a00+a03);
  a05=(a20*a03);
  if (res[0]!=0) res[0][13]=a05;
  a15=(-a15);
  a15=sin(a15);
  a09=(a09*a15);
  a00=(a00+a09);
  a18=(-a18);
  a18=sin(a18);
  a13=(a13*a18);
  a00=(a00-a13);
  if (res[0]!=0) res[0][14]=a00;
  if (res[0]!=0) res[0][15]=a06;
  if (res[0]!=0) res[0][16]=a03;
  if (res[0]!=0) res[0][17]=a22;
  a20=(a20*a10);
  a07=(a07+a20);
  if (res[0]!=0) res[0][18]=a07;
  a16=casadi_fabs(a16);
  a07=1.;
  a16=(a16<=a07);
  a16=(!a16);
  a20=2.;
  a16=(a16?a20:0);
  if (res[0]!=0) res[0][19]=a16;
  a16=256.;
  a08=(a08==a23);
  a23=(a08?a07:0);
  a08=(!a08);
  a12=casadi_fabs(a12);
  a20=casadi_inf;
  a12=(a12<a20);
  a12=(a12?a07:0);
  a08=(a08?a12:0);
  a23=(a23+a08);
  a07=(a07-a23);
  a16=(a16*a07);
  if (res[0]!=0) res[0][20]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f43(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s44;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_bogie_forward:(c[16],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f44(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[1]? arg[1][4] : 0;
  a02=arg[4]? arg[4][0] : 0;
  a03=(a01<=a02);
  a04=(!a03);
  a05=arg[1]? arg[1][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[1]? arg[1][1] : 0;
  a08=arg[0]? arg[0][1] : 0;
  a09=arg[0]? arg[0][0] : 0;
  a09=(a02/a09);
  a10=asin(a09);
  a11=(a08+a10);
  a12=arg[1]? arg[1][5] : 0;
  a13=(a11-a12);
  a14=sin(a13);
  a14=(a07*a14);
  a15=arg[0]? arg[0][2] : 0;
  a15=(a14/a15);
  a16=asin(a15);
  a17=(a06-a16);
  a18=-3.1415926535897931e+00;
  a17=(a17+a18);
  a18=cos(a17);
  a18=(a05*a18);
  a19=(a01-a02);
  a20=(a19/a01);
  a21=casadi_sq(a20);
  a22=(a18*a21);
  a12=(a12-a11);
  a23=cos(a12);
  a23=(a07*a23);
  a24=(a22*a23);
  a24=(a04?a24:0);
  a24=(a04?a24:0);
  a25=1.;
  a26=(a03?a25:0);
  a27=casadi_sq(a19);
  a28=arg[0]? arg[0][4] : 0;
  a27=(a27/a28);
  a27=(a25-a27);
  a27=sqrt(a27);
  a27=(a04?a27:0);
  a26=(a26+a27);
  a27=casadi_sq(a26);
  a28=(a18*a27);
  a29=(a28*a23);
  a24=(a24+a29);
  a29=(a26*a27);
  a29=(a01*a29);
  a30=arg[1]? arg[1][6] : 0;
  a30=(a17+a30);
  a31=cos(a30);
  a32=arg[1]? arg[1][3] : 0;
  a33=(a31*a32);
  a34=(a29*a33);
  a24=(a24-a34);
  a34=(a26*a01);
  a35=(a21*a33);
  a36=(a34*a35);
  a36=(-a36);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a24=(a24+a36);
  a36=(a18*a29);
  a24=(a24+a36);
  a36=(a22*a34);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a24=(a24+a36);
  a36=(a23*a35);
  a36=(-a36);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a24=(a24+a36);
  a36=(a33*a27);
  a37=(a23*a36);
  a24=(a24-a37);
  a24=(a00*a24);
  a37=arg[0]? arg[0][6] : 0;
  a38=arg[2]? arg[2][0] : 0;
  a39=(a33*a38);
  a37=(a37-a39);
  a39=(a18-a33);
  a40=arg[2]? arg[2][1] : 0;
  a41=(a39*a40);
  a37=(a37+a41);
  a41=(a23*a21);
  a42=(a04?a41:0);
  a42=(a04?a42:0);
  a43=(a23*a27);
  a42=(a42+a43);
  a42=(a42+a29);
  a44=(a34*a21);
  a45=(a04?a44:0);
  a45=(a04?a45:0);
  a42=(a42+a45);
  a45=(a37*a42);
  a24=(a24-a45);
  a45=arg[1]? arg[1][0] : 0;
  a46=cos(a11);
  a46=(a45*a46);
  a47=(a46*a40);
  a48=(a23*a40);
  a49=(a47+a48);
  a50=(a04?a22:0);
  a50=(a04?a50:0);
  a50=(a50+a28);
  a51=(-a35);
  a51=(a04?a51:0);
  a51=(a04?a51:0);
  a50=(a50+a51);
  a50=(a50-a36);
  a51=(a49*a50);
  a24=(a24-a51);
  a51=(a20*a46);
  a52=(a39*a51);
  a52=(-a52);
  a52=(a04?a52:0);
  a53=(-a20);
  a53=(a04?a53:0);
  a53=(a46+a53);
  a54=(a26*a53);
  a52=(a52-a54);
  a52=(a20*a52);
  a54=(a20*a39);
  a34=(a23+a34);
  a55=(a20*a34);
  a56=(a04?a55:0);
  a57=(a04?a19:0);
  a12=sin(a12);
  a12=(a07*a12);
  a57=(a57+a12);
  a58=(a26*a57);
  a56=(a56-a58);
  a59=(a54*a56);
  a52=(a52+a59);
  a52=(a04?a52:0);
  a59=(a26*a46);
  a60=(a39*a59);
  a56=(a56-a60);
  a53=(a20*a53);
  a53=(a04?a53:0);
  a56=(a56+a53);
  a56=(a26*a56);
  a52=(a52+a56);
  a55=(-a55);
  a55=(a04?a55:0);
  a58=(a58+a55);
  a57=(a20*a57);
  a57=(a04?a57:0);
  a34=(a26*a34);
  a57=(a57+a34);
  a57=(a39*a57);
  a58=(a58+a57);
  a58=(a26*a58);
  a52=(a52+a58);
  a58=(a24/a52);
  if (res[0]!=0) res[0][0]=a58;
  a49=(a39*a49);
  a58=(a20*a49);
  a57=(a37*a51);
  a58=(a58+a57);
  a57=(a46*a00);
  a57=(a57*a54);
  a58=(a58-a57);
  a58=(a04?a58:0);
  a57=(a58/a52);
  if (res[0]!=0) res[0][1]=a57;
  a44=(-a44);
  a44=(a04?a44:0);
  a44=(a04?a44:0);
  a44=(a44-a29);
  a41=(-a41);
  a41=(a04?a41:0);
  a41=(a04?a41:0);
  a44=(a44+a41);
  a44=(a44-a43);
  a43=(a46*a21);
  a43=(a04?a43:0);
  a43=(a04?a43:0);
  a44=(a44+a43);
  a27=(a46*a27);
  a44=(a44+a27);
  a27=(a37*a44);
  a43=(a27/a52);
  a43=(-a43);
  if (res[0]!=0) res[0][2]=a43;
  a49=(a26*a49);
  a00=(a00*a60);
  a49=(a49-a00);
  a37=(a37*a59);
  a49=(a49+a37);
  a37=(a49/a52);
  if (res[0]!=0) res[0][3]=a37;
  a37=(a50-a42);
  a00=(a37/a52);
  if (res[1]!=0) res[1][0]=a00;
  a54=(a51-a54);
  a54=(a04?a54:0);
  a00=(a54/a52);
  if (res[1]!=0) res[1][1]=a00;
  a00=(a44/a52);
  a00=(-a00);
  if (res[1]!=0) res[1][2]=a00;
  a00=(a26*a39);
  a00=(a59-a00);
  a60=(a00/a52);
  if (res[1]!=0) res[1][3]=a60;
  a60=(-a11);
  a43=sin(a60);
  a43=(a45*a43);
  a43=(a01+a43);
  a50=(a50*a43);
  a21=(a20*a21);
  a21=(a01*a21);
  a41=(a18*a21);
  a41=(a04?a41:0);
  a29=(a22*a12);
  a41=(a41+a29);
  a41=(a04?a41:0);
  a29=(a28*a19);
  a41=(a41+a29);
  a41=(a04?a41:0);
  a29=(a28*a12);
  a41=(a41+a29);
  a21=(a21*a33);
  a21=(-a21);
  a21=(a04?a21:0);
  a21=(a04?a21:0);
  a21=(a04?a21:0);
  a41=(a41+a21);
  a19=(a19*a36);
  a19=(-a19);
  a19=(a04?a19:0);
  a41=(a41+a19);
  a19=(a12*a35);
  a19=(-a19);
  a19=(a04?a19:0);
  a19=(a04?a19:0);
  a41=(a41+a19);
  a19=(a12*a36);
  a41=(a41-a19);
  a50=(a50-a41);
  a19=(a50/a52);
  if (res[1]!=0) res[1][4]=a19;
  a19=(a39*a43);
  a21=(a20*a19);
  a21=(-a21);
  a21=(a04?a21:0);
  a29=(a20*a12);
  a57=(a18*a29);
  a57=(a04?a57:0);
  a34=(a18*a59);
  a57=(a57-a34);
  a22=(a22*a01);
  a22=(a04?a22:0);
  a22=(a04?a22:0);
  a57=(a57+a22);
  a28=(a28*a01);
  a57=(a57+a28);
  a28=(a26*a23);
  a22=(a28*a33);
  a57=(a57-a22);
  a28=(a18*a28);
  a57=(a57+a28);
  a28=(a59*a33);
  a57=(a57+a28);
  a29=(a29*a33);
  a29=(-a29);
  a29=(a04?a29:0);
  a57=(a57+a29);
  a35=(a35*a01);
  a35=(-a35);
  a35=(a04?a35:0);
  a35=(a04?a35:0);
  a57=(a57+a35);
  a36=(a36*a01);
  a57=(a57-a36);
  a21=(a21+a57);
  a36=(a21/a52);
  if (res[1]!=0) res[1][5]=a36;
  a36=0.;
  if (res[1]!=0) res[1][6]=a36;
  a35=(a18*a51);
  a29=(a20*a23);
  a28=(a29*a33);
  a35=(a35+a28);
  a35=(a04?a35:0);
  a28=(a26*a12);
  a22=(a28*a33);
  a35=(a35-a22);
  a29=(a18*a29);
  a29=(-a29);
  a29=(a04?a29:0);
  a35=(a35+a29);
  a28=(a18*a28);
  a35=(a35+a28);
  a28=(a51*a33);
  a28=(-a28);
  a28=(a04?a28:0);
  a35=(a35+a28);
  a19=(a26*a19);
  a19=(a35-a19);
  a28=(a19/a52);
  if (res[1]!=0) res[1][7]=a28;
  if (res[1]!=0) res[1][8]=a36;
  if (res[1]!=0) res[1][9]=a36;
  if (res[1]!=0) res[1][10]=a36;
  if (res[1]!=0) res[1][11]=a36;
  a17=(-a17);
  a28=sin(a17);
  a28=(a05*a28);
  a28=(a01+a28);
  a30=(-a30);
  a29=sin(a30);
  a29=(a32*a29);
  a28=(a28-a29);
  a42=(a42*a28);
  a42=(a42-a41);
  a41=(a42/a52);
  if (res[1]!=0) res[1][12]=a41;
  a51=(a51*a28);
  a51=(-a51);
  a51=(a04?a51:0);
  a57=(a57+a51);
  a51=(a57/a52);
  if (res[1]!=0) res[1][13]=a51;
  a51=(a44*a28);
  a41=(a51/a52);
  if (res[1]!=0) res[1][14]=a41;
  a59=(a59*a28);
  a35=(a35-a59);
  a59=(a35/a52);
  if (res[1]!=0) res[1][15]=a59;
  a59=arg[0]? arg[0][10] : 0;
  a41=arg[5]? arg[5][0] : 0;
  a29=arg[0]? arg[0][9] : 0;
  a22=arg[0]? arg[0][7] : 0;
  a06=(a16-a06);
  a22=(a22-a06);
  a22=(a22-a11);
  a34=arg[0]? arg[0][8] : 0;
  a34=(a22-a34);
  a55=arg[3]? arg[3][0] : 0;
  a34=(a34*a55);
  a29=(a29?a34:0);
  a41=(a41+a29);
  a29=casadi_fmax(a36,a41);
  a59=(a59?a29:0);
  a29=arg[0]? arg[0][11] : 0;
  a29=(a29?a41:0);
  a59=(a59+a29);
  if (res[2]!=0) res[2][0]=a59;
  a29=-1.5707963267948966e+00;
  a03=(a03?a29:0);
  a20=acos(a20);
  a20=(-a20);
  a04=(a04?a20:0);
  a03=(a03+a04);
  if (res[3]!=0) res[3][0]=a03;
  if (res[4]!=0) res[4][0]=a60;
  a60=(-a13);
  if (res[4]!=0) res[4][1]=a60;
  if (res[4]!=0) res[4][2]=a17;
  if (res[4]!=0) res[4][3]=a30;
  if (res[5]!=0) res[5][0]=a22;
  if (res[6]!=0) res[6][0]=a36;
  a02=(a02+a01);
  if (res[6]!=0) res[6][1]=a02;
  a13=cos(a13);
  a07=(a07*a13);
  a07=(a46-a07);
  if (res[6]!=0) res[6][2]=a07;
  a11=sin(a11);
  a45=(a45*a11);
  a02=(a02-a45);
  a14=(a14+a02);
  if (res[6]!=0) res[6][3]=a14;
  a14=arg[0]? arg[0][12] : 0;
  a45=(a14-a16);
  a11=cos(a45);
  a11=(a32*a11);
  a11=(a46-a11);
  a13=cos(a06);
  a13=(a05*a13);
  a13=(a11+a13);
  if (res[6]!=0) res[6][4]=a13;
  a45=sin(a45);
  a45=(a32*a45);
  a45=(a02+a45);
  a06=sin(a06);
  a05=(a05*a06);
  a05=(a45+a05);
  if (res[6]!=0) res[6][5]=a05;
  if (res[6]!=0) res[6][6]=a11;
  if (res[6]!=0) res[6][7]=a45;
  if (res[6]!=0) res[6][8]=a46;
  if (res[6]!=0) res[6][9]=a02;
  a02=3.1415926535897931e+00;
  a02=(a02+a10);
  a02=(a02-a08);
  if (res[7]!=0) res[7][0]=a02;
  a16=(a16+a14);
  a16=(-a16);
  if (res[7]!=0) res[7][1]=a16;
  if (res[8]!=0) res[8][0]=a36;
  if (res[8]!=0) res[8][1]=a25;
  a46=(-a46);
  if (res[8]!=0) res[8][2]=a46;
  if (res[8]!=0) res[8][3]=a36;
  a46=sin(a03);
  a16=(-a46);
  if (res[8]!=0) res[8][4]=a16;
  a03=cos(a03);
  if (res[8]!=0) res[8][5]=a03;
  a14=(a01*a03);
  a14=(a14+a12);
  a12=(a14*a46);
  a02=(a01*a46);
  a23=(a23-a02);
  a02=(a23*a03);
  a12=(a12+a02);
  a12=(-a12);
  if (res[8]!=0) res[8][6]=a12;
  if (res[8]!=0) res[8][7]=a36;
  if (res[8]!=0) res[8][8]=a36;
  if (res[8]!=0) res[8][9]=a25;
  if (res[8]!=0) res[8][10]=a36;
  a33=(a33-a18);
  if (res[8]!=0) res[8][11]=a33;
  a33=-1.;
  if (res[8]!=0) res[8][12]=a33;
  if (res[8]!=0) res[8][13]=a36;
  a43=(-a43);
  if (res[8]!=0) res[8][14]=a43;
  if (res[8]!=0) res[8][15]=a36;
  a43=(-a03);
  if (res[8]!=0) res[8][16]=a43;
  if (res[8]!=0) res[8][17]=a16;
  a23=(a23*a46);
  a14=(a14*a03);
  a23=(a23-a14);
  if (res[8]!=0) res[8][18]=a23;
  if (res[8]!=0) res[8][19]=a36;
  if (res[8]!=0) res[8][20]=a33;
  if (res[8]!=0) res[8][21]=a36;
  if (res[8]!=0) res[8][22]=a36;
  a28=(-a28);
  if (res[8]!=0) res[8][23]=a28;
  if (res[9]!=0) res[9][0]=a36;
  a28=arg[0]? arg[0][13] : 0;
  if (res[9]!=0) res[9][1]=a28;
  a48=(a59-a48);
  a48=(a48-a47);
  if (res[9]!=0) res[9][2]=a48;
  a31=(a31*a38);
  a31=(a31*a32);
  a32=arg[0]? arg[0][14] : 0;
  a59=(a59+a32);
  a40=(a40*a39);
  a59=(a59+a40);
  a31=(a31-a59);
  if (res[9]!=0) res[9][3]=a31;
  a31=(-a09);
  if (res[10]!=0) res[10][0]=a31;
  a31=(-a15);
  if (res[10]!=0) res[10][1]=a31;
  a26=casadi_fabs(a26);
  a01=(a01*a26);
  a07=(a07-a01);
  if (res[11]!=0) res[11][0]=a07;
  if (res[11]!=0) res[11][1]=a25;
  a09=casadi_fabs(a09);
  a09=(a09<=a25);
  a09=(!a09);
  a09=(a09?a25:0);
  a15=casadi_fabs(a15);
  a15=(a15<=a25);
  a15=(!a15);
  a01=2.;
  a15=(a15?a01:0);
  a09=(a09+a15);
  a15=64.;
  a07=(a36<=a07);
  a07=(a07?a25:0);
  a07=(a25-a07);
  a15=(a15*a07);
  a09=(a09+a15);
  a15=128.;
  a36=(a52!=a36);
  a52=casadi_fabs(a52);
  a07=casadi_inf;
  a52=(a52<a07);
  a35=casadi_fabs(a35);
  a35=(a35<a07);
  a51=casadi_fabs(a51);
  a51=(a51<a07);
  a57=casadi_fabs(a57);
  a57=(a57<a07);
  a42=casadi_fabs(a42);
  a42=(a42<a07);
  a19=casadi_fabs(a19);
  a19=(a19<a07);
  a21=casadi_fabs(a21);
  a21=(a21<a07);
  a50=casadi_fabs(a50);
  a50=(a50<a07);
  a00=casadi_fabs(a00);
  a00=(a00<a07);
  a44=casadi_fabs(a44);
  a44=(a44<a07);
  a54=casadi_fabs(a54);
  a54=(a54<a07);
  a37=casadi_fabs(a37);
  a37=(a37<a07);
  a49=casadi_fabs(a49);
  a49=(a49<a07);
  a27=casadi_fabs(a27);
  a27=(a27<a07);
  a58=casadi_fabs(a58);
  a58=(a58<a07);
  a24=casadi_fabs(a24);
  a24=(a24<a07);
  a24=(a24?a25:0);
  a58=(a58?a24:0);
  a27=(a27?a58:0);
  a49=(a49?a27:0);
  a37=(a37?a49:0);
  a54=(a54?a37:0);
  a44=(a44?a54:0);
  a00=(a00?a44:0);
  a50=(a50?a00:0);
  a21=(a21?a50:0);
  a19=(a19?a21:0);
  a42=(a42?a19:0);
  a57=(a57?a42:0);
  a51=(a51?a57:0);
  a35=(a35?a51:0);
  a52=(a52?a35:0);
  a36=(a36?a52:0);
  a25=(a25-a36);
  a15=(a15*a25);
  a09=(a09+a15);
  a15=arg[0]? arg[0][15] : 0;
  a09=(a09+a15);
  if (res[12]!=0) res[12][0]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f44(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_B_bogie_forward:(c[16x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f45(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f45(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s36;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 61;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 61*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_B_bogie_forward:(c[16x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f46(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f44(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f46(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s41;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 61;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 61*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_bogie_forward_consts:(geom[7],loads[3],spring[2])->(c[16]) */
static int casadi_f47(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][3]=a08;
  a06=arg[0]? arg[0][4] : 0;
  a06=casadi_sq(a06);
  if (res[0]!=0) res[0][4]=a06;
  a06=arg[1]? arg[1][0] : 0;
  a07=3.;
  a09=arg[1]? arg[1][1] : 0;
  a10=(a07*a09);
  a10=(a06+a10);
  if (res[0]!=0) res[0][5]=a10;
  a10=arg[1]? arg[1][2] : 0;
  a11=(a06*a10);
  if (res[0]!=0) res[0][6]=a11;
  a11=-3.1415926535897931e+00;
  a12=(a04+a11);
  if (res[0]!=0) res[0][7]=a12;
  a11=(a04+a11);
  a12=sin(a02);
  a12=(a12*a01);
  a12=(-a12);
  a13=cos(a02);
  a13=(a01*a13);
  a00=(a00-a13);
  a12=atan2(a12,a00);
  a02=(a12-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a00=sin(a04);
  a13=casadi_sq(a00);
  a14=casadi_sq(a03);
  a13=(a13*a14);
  a02=(a02+a13);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a03);
  a00=atan2(a00,a05);
  a01=(a01-a00);
  a11=(a11-a01);
  a11=(a11-a12);
  if (res[0]!=0) res[0][8]=a11;
  a12=arg[2]? arg[2][0] : 0;
  a01=0.;
  a00=(a12==a01);
  a00=(!a00);
  if (res[0]!=0) res[0][9]=a00;
  a00=arg[2]? arg[2][1] : 0;
  a00=(a01<a00);
  if (res[0]!=0) res[0][10]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][11]=a00;
  a08=(a08+a04);
  if (res[0]!=0) res[0][12]=a08;
  a07=(a07*a09);
  a07=(a06+a07);
  if (res[0]!=0) res[0][13]=a07;
  a06=(a06*a10);
  if (res[0]!=0) res[0][14]=a06;
  a06=256.;
  a10=1.;
  a12=(a12==a01);
  a01=(a12?a10:0);
  a12=(!a12);
  a11=casadi_fabs(a11);
  a07=casadi_inf;
  a11=(a11<a07);
  a11=(a11?a10:0);
  a12=(a12?a11:0);
  a01=(a01+a12);
  a10=(a10-a01);
  a06=(a06*a10);
  if (res[0]!=0) res[0][15]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f47(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_bogie_forward:(c[13],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f48(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[5]? arg[5][0] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a02=(a01/a02);
  a03=casadi_fabs(a02);
  a04=1.;
  a03=(a03<=a04);
  a03=(!a03);
  a03=(a03?a04:0);
  a05=arg[1]? arg[1][1] : 0;
  a06=arg[0]? arg[0][1] : 0;
  a02=asin(a02);
  a06=(a06+a02);
  a02=arg[1]? arg[1][5] : 0;
  a07=(a06-a02);
  a08=sin(a07);
  a08=(a05*a08);
  a09=arg[0]? arg[0][2] : 0;
  a08=(a08/a09);
  a09=casadi_fabs(a08);
  a09=(a09<=a04);
  a09=(!a09);
  a10=2.;
  a09=(a09?a10:0);
  a03=(a03+a09);
  a09=64.;
  a10=0.;
  a11=arg[1]? arg[1][0] : 0;
  a12=cos(a06);
  a12=(a11*a12);
  a07=cos(a07);
  a07=(a05*a07);
  a07=(a12-a07);
  a13=arg[1]? arg[1][4] : 0;
  a14=(a13<=a01);
  a15=(a14?a04:0);
  a14=(!a14);
  a01=(a13-a01);
  a16=casadi_sq(a01);
  a17=arg[0]? arg[0][3] : 0;
  a16=(a16/a17);
  a16=(a04-a16);
  a16=sqrt(a16);
  a16=(a14?a16:0);
  a15=(a15+a16);
  a16=casadi_fabs(a15);
  a16=(a13*a16);
  a07=(a07-a16);
  a07=(a10<=a07);
  a07=(a07?a04:0);
  a07=(a04-a07);
  a09=(a09*a07);
  a03=(a03+a09);
  a09=128.;
  a07=(a01/a13);
  a16=arg[1]? arg[1][2] : 0;
  a17=arg[0]? arg[0][4] : 0;
  a08=asin(a08);
  a18=(a17-a08);
  a19=-3.1415926535897931e+00;
  a18=(a18+a19);
  a19=cos(a18);
  a19=(a16*a19);
  a20=arg[1]? arg[1][6] : 0;
  a20=(a18+a20);
  a21=cos(a20);
  a22=arg[1]? arg[1][3] : 0;
  a21=(a21*a22);
  a23=(a19-a21);
  a24=(a07*a12);
  a25=(a23*a24);
  a25=(-a25);
  a25=(a14?a25:0);
  a26=(-a07);
  a26=(a14?a26:0);
  a26=(a12+a26);
  a27=(a15*a26);
  a25=(a25-a27);
  a25=(a07*a25);
  a27=(a07*a23);
  a02=(a02-a06);
  a28=cos(a02);
  a28=(a05*a28);
  a29=(a15*a13);
  a30=(a28+a29);
  a31=(a07*a30);
  a32=(a14?a31:0);
  a33=(a14?a01:0);
  a02=sin(a02);
  a05=(a05*a02);
  a33=(a33+a05);
  a02=(a15*a33);
  a32=(a32-a02);
  a34=(a27*a32);
  a25=(a25+a34);
  a25=(a14?a25:0);
  a34=(a15*a12);
  a35=(a23*a34);
  a32=(a32-a35);
  a26=(a07*a26);
  a26=(a14?a26:0);
  a32=(a32+a26);
  a32=(a15*a32);
  a25=(a25+a32);
  a31=(-a31);
  a31=(a14?a31:0);
  a02=(a02+a31);
  a33=(a07*a33);
  a33=(a14?a33:0);
  a30=(a15*a30);
  a33=(a33+a30);
  a33=(a23*a33);
  a02=(a02+a33);
  a02=(a15*a02);
  a25=(a25+a02);
  a02=(a25!=a10);
  a33=casadi_fabs(a25);
  a30=casadi_inf;
  a33=(a33<a30);
  a31=(a19*a24);
  a32=(a07*a28);
  a26=(a32*a21);
  a31=(a31+a26);
  a31=(a14?a31:0);
  a26=(a15*a05);
  a36=(a26*a21);
  a31=(a31-a36);
  a32=(a19*a32);
  a32=(-a32);
  a32=(a14?a32:0);
  a31=(a31+a32);
  a26=(a19*a26);
  a31=(a31+a26);
  a26=(a24*a21);
  a26=(-a26);
  a26=(a14?a26:0);
  a31=(a31+a26);
  a18=(-a18);
  a18=sin(a18);
  a16=(a16*a18);
  a16=(a13+a16);
  a20=(-a20);
  a20=sin(a20);
  a22=(a22*a20);
  a16=(a16-a22);
  a22=(a34*a16);
  a22=(a31-a22);
  a20=casadi_fabs(a22);
  a20=(a20<a30);
  a18=casadi_sq(a07);
  a26=(a29*a18);
  a32=(-a26);
  a32=(a14?a32:0);
  a32=(a14?a32:0);
  a36=casadi_sq(a15);
  a37=(a15*a36);
  a37=(a13*a37);
  a32=(a32-a37);
  a38=(a28*a18);
  a39=(-a38);
  a39=(a14?a39:0);
  a39=(a14?a39:0);
  a32=(a32+a39);
  a39=(a28*a36);
  a32=(a32-a39);
  a40=(a12*a18);
  a40=(a14?a40:0);
  a40=(a14?a40:0);
  a32=(a32+a40);
  a40=(a12*a36);
  a32=(a32+a40);
  a40=(a32*a16);
  a41=casadi_fabs(a40);
  a41=(a41<a30);
  a42=(a07*a05);
  a43=(a19*a42);
  a43=(a14?a43:0);
  a44=(a19*a34);
  a43=(a43-a44);
  a44=(a19*a18);
  a45=(a44*a13);
  a45=(a14?a45:0);
  a45=(a14?a45:0);
  a43=(a43+a45);
  a45=(a19*a36);
  a46=(a45*a13);
  a43=(a43+a46);
  a46=(a15*a28);
  a47=(a46*a21);
  a43=(a43-a47);
  a46=(a19*a46);
  a43=(a43+a46);
  a46=(a34*a21);
  a43=(a43+a46);
  a42=(a42*a21);
  a42=(-a42);
  a42=(a14?a42:0);
  a43=(a43+a42);
  a42=(a18*a21);
  a46=(a42*a13);
  a46=(-a46);
  a46=(a14?a46:0);
  a46=(a14?a46:0);
  a43=(a43+a46);
  a36=(a21*a36);
  a46=(a36*a13);
  a43=(a43-a46);
  a46=(a24*a16);
  a46=(-a46);
  a46=(a14?a46:0);
  a46=(a43+a46);
  a47=casadi_fabs(a46);
  a47=(a47<a30);
  a38=(a14?a38:0);
  a38=(a14?a38:0);
  a38=(a38+a39);
  a38=(a38+a37);
  a26=(a14?a26:0);
  a26=(a14?a26:0);
  a38=(a38+a26);
  a16=(a38*a16);
  a18=(a07*a18);
  a18=(a13*a18);
  a26=(a19*a18);
  a26=(a14?a26:0);
  a39=(a44*a05);
  a26=(a26+a39);
  a26=(a14?a26:0);
  a39=(a45*a01);
  a26=(a26+a39);
  a26=(a14?a26:0);
  a39=(a45*a05);
  a26=(a26+a39);
  a18=(a18*a21);
  a18=(-a18);
  a18=(a14?a18:0);
  a18=(a14?a18:0);
  a18=(a14?a18:0);
  a26=(a26+a18);
  a01=(a01*a36);
  a01=(-a01);
  a01=(a14?a01:0);
  a26=(a26+a01);
  a01=(a05*a42);
  a01=(-a01);
  a01=(a14?a01:0);
  a01=(a14?a01:0);
  a26=(a26+a01);
  a05=(a05*a36);
  a26=(a26-a05);
  a16=(a16-a26);
  a05=casadi_fabs(a16);
  a05=(a05<a30);
  a01=(-a06);
  a01=sin(a01);
  a11=(a11*a01);
  a13=(a13+a11);
  a11=(a23*a13);
  a01=(a15*a11);
  a31=(a31-a01);
  a01=casadi_fabs(a31);
  a01=(a01<a30);
  a11=(a07*a11);
  a11=(-a11);
  a11=(a14?a11:0);
  a11=(a11+a43);
  a43=casadi_fabs(a11);
  a43=(a43<a30);
  a18=(a14?a44:0);
  a18=(a14?a18:0);
  a18=(a18+a45);
  a39=(-a42);
  a39=(a14?a39:0);
  a39=(a14?a39:0);
  a18=(a18+a39);
  a18=(a18-a36);
  a13=(a18*a13);
  a13=(a13-a26);
  a26=casadi_fabs(a13);
  a26=(a26<a30);
  a39=(a15*a23);
  a39=(a34-a39);
  a48=casadi_fabs(a39);
  a48=(a48<a30);
  a49=casadi_fabs(a32);
  a49=(a49<a30);
  a50=(a24-a27);
  a51=(a14?a50:0);
  a51=casadi_fabs(a51);
  a51=(a51<a30);
  a52=(a18-a38);
  a53=casadi_fabs(a52);
  a53=(a53<a30);
  a54=arg[2]? arg[2][1] : 0;
  a55=(a12*a54);
  a56=(a28*a54);
  a55=(a55+a56);
  a56=(a23*a55);
  a57=(a15*a56);
  a58=arg[0]? arg[0][5] : 0;
  a35=(a58*a35);
  a57=(a57-a35);
  a35=arg[0]? arg[0][6] : 0;
  a59=arg[2]? arg[2][0] : 0;
  a59=(a21*a59);
  a35=(a35-a59);
  a23=(a23*a54);
  a35=(a35+a23);
  a34=(a35*a34);
  a57=(a57+a34);
  a34=casadi_fabs(a57);
  a34=(a34<a30);
  a23=(a35*a32);
  a54=casadi_fabs(a23);
  a54=(a54<a30);
  a56=(a07*a56);
  a24=(a35*a24);
  a56=(a56+a24);
  a12=(a12*a58);
  a12=(a12*a27);
  a56=(a56-a12);
  a56=(a14?a56:0);
  a12=casadi_fabs(a56);
  a12=(a12<a30);
  a27=(a44*a28);
  a27=(a14?a27:0);
  a27=(a14?a27:0);
  a45=(a45*a28);
  a27=(a27+a45);
  a21=(a37*a21);
  a27=(a27-a21);
  a21=(a29*a42);
  a21=(-a21);
  a21=(a14?a21:0);
  a21=(a14?a21:0);
  a27=(a27+a21);
  a19=(a19*a37);
  a27=(a27+a19);
  a44=(a44*a29);
  a44=(a14?a44:0);
  a44=(a14?a44:0);
  a27=(a27+a44);
  a42=(a28*a42);
  a42=(-a42);
  a42=(a14?a42:0);
  a42=(a14?a42:0);
  a27=(a27+a42);
  a28=(a28*a36);
  a27=(a27-a28);
  a58=(a58*a27);
  a35=(a35*a38);
  a58=(a58-a35);
  a55=(a55*a18);
  a58=(a58-a55);
  a55=casadi_fabs(a58);
  a55=(a55<a30);
  a55=(a55?a04:0);
  a12=(a12?a55:0);
  a54=(a54?a12:0);
  a34=(a34?a54:0);
  a53=(a53?a34:0);
  a51=(a51?a53:0);
  a49=(a49?a51:0);
  a48=(a48?a49:0);
  a26=(a26?a48:0);
  a43=(a43?a26:0);
  a01=(a01?a43:0);
  a05=(a05?a01:0);
  a47=(a47?a05:0);
  a41=(a41?a47:0);
  a20=(a20?a41:0);
  a33=(a33?a20:0);
  a02=(a02?a33:0);
  a04=(a04-a02);
  a09=(a09*a04);
  a03=(a03+a09);
  a09=arg[0]? arg[0][7] : 0;
  a03=(a03+a09);
  a09=(a03==a10);
  a09=(!a09);
  a04=casadi_nan;
  a09=(a09?a04:0);
  a04=(a00+a09);
  if (res[0]!=0) res[0][0]=a04;
  a02=arg[0]? arg[0][11] : 0;
  a33=arg[6]? arg[6][0] : 0;
  a20=arg[0]? arg[0][10] : 0;
  a41=arg[0]? arg[0][8] : 0;
  a08=(a08-a17);
  a41=(a41-a08);
  a41=(a41-a06);
  a06=arg[0]? arg[0][9] : 0;
  a41=(a41-a06);
  a06=arg[3]? arg[3][0] : 0;
  a41=(a41*a06);
  a20=(a20?a41:0);
  a33=(a33+a20);
  a20=casadi_fmax(a10,a33);
  a02=(a02?a20:0);
  a20=arg[0]? arg[0][12] : 0;
  a20=(a20?a33:0);
  a02=(a02+a20);
  a39=(a39*a02);
  a31=(a31*a00);
  a39=(a39+a31);
  a31=arg[7]? arg[7][2] : 0;
  a22=(a22*a31);
  a39=(a39+a22);
  a57=(a57+a39);
  a57=(a57/a25);
  a57=(a57+a09);
  if (res[0]!=0) res[0][1]=a57;
  a39=(a31+a09);
  if (res[0]!=0) res[0][2]=a39;
  a52=(a52*a02);
  a13=(a13*a00);
  a52=(a52+a13);
  a16=(a16*a31);
  a52=(a52+a16);
  a58=(a58+a52);
  a58=(a58/a25);
  a58=(a58+a09);
  if (res[1]!=0) res[1][0]=a58;
  a50=(a50*a02);
  a50=(a14?a50:0);
  a11=(a11*a00);
  a50=(a50+a11);
  a46=(a46*a31);
  a50=(a50+a46);
  a56=(a56+a50);
  a56=(a56/a25);
  a56=(a56+a09);
  a50=(a07*a56);
  a50=(a14?a50:0);
  a46=(a15*a57);
  a50=(a50+a46);
  if (res[1]!=0) res[1][1]=a50;
  a40=(a40*a31);
  a32=(a32*a02);
  a40=(a40-a32);
  a40=(a40-a23);
  a40=(a40/a25);
  a40=(a40+a09);
  if (res[1]!=0) res[1][2]=a40;
  a15=(a56*a15);
  a07=(a07*a57);
  a07=(-a07);
  a14=(a14?a07:0);
  a15=(a15+a14);
  if (res[2]!=0) res[2][0]=a15;
  if (res[3]!=0) res[3][0]=a02;
  a02=(a58<=a10);
  a02=(!a02);
  a15=arg[4]? arg[4][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a07=(a58*a14);
  a07=(a15+a07);
  a02=(a02?a07:0);
  a04=casadi_fabs(a04);
  a02=(a02-a04);
  if (res[4]!=0) res[4][0]=a02;
  if (res[4]!=0) res[4][1]=a58;
  a04=(a56*a14);
  a57=casadi_fabs(a57);
  a04=(a04-a57);
  if (res[4]!=0) res[4][2]=a04;
  if (res[4]!=0) res[4][3]=a56;
  a10=(a40<=a10);
  a10=(!a10);
  a14=(a40*a14);
  a15=(a15+a14);
  a10=(a10?a15:0);
  a39=casadi_fabs(a39);
  a10=(a10-a39);
  if (res[4]!=0) res[4][4]=a10;
  if (res[4]!=0) res[4][5]=a40;
  a02=casadi_fmin(a02,a58);
  a02=casadi_fmin(a02,a04);
  a02=casadi_fmin(a02,a56);
  a02=casadi_fmin(a02,a10);
  a02=casadi_fmin(a02,a40);
  a02=(a02+a09);
  if (res[5]!=0) res[5][0]=a02;
  if (res[6]!=0) res[6][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f48(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s47;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_B_bogie_forward:(c[13x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f49(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=13;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f49(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s48;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_B_bogie_forward:(c[13x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f50(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f48(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=13;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f50(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_B_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s49;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[13]) */
static int casadi_f51(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[0]? arg[0][4] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][3]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  if (res[0]!=0) res[0][4]=a08;
  a08=arg[1]? arg[1][0] : 0;
  a06=3.;
  a07=arg[1]? arg[1][1] : 0;
  a06=(a06*a07);
  a06=(a08+a06);
  if (res[0]!=0) res[0][5]=a06;
  a06=arg[1]? arg[1][2] : 0;
  a08=(a08*a06);
  if (res[0]!=0) res[0][6]=a08;
  a08=256.;
  a06=1.;
  a07=arg[2]? arg[2][0] : 0;
  a09=0.;
  a10=(a07==a09);
  a11=(a10?a06:0);
  a10=(!a10);
  a12=-3.1415926535897931e+00;
  a13=(a04+a12);
  a14=sin(a02);
  a14=(a14*a01);
  a14=(-a14);
  a15=cos(a02);
  a15=(a01*a15);
  a00=(a00-a15);
  a14=atan2(a14,a00);
  a02=(a14-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a00=sin(a04);
  a15=casadi_sq(a00);
  a16=casadi_sq(a03);
  a15=(a15*a16);
  a02=(a02+a15);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a03);
  a00=atan2(a00,a05);
  a01=(a01-a00);
  a13=(a13-a01);
  a13=(a13-a14);
  a14=casadi_fabs(a13);
  a01=casadi_inf;
  a14=(a14<a01);
  a14=(a14?a06:0);
  a10=(a10?a14:0);
  a11=(a11+a10);
  a06=(a06-a11);
  a08=(a08*a06);
  if (res[0]!=0) res[0][7]=a08;
  a04=(a04+a12);
  if (res[0]!=0) res[0][8]=a04;
  if (res[0]!=0) res[0][9]=a13;
  a07=(a07==a09);
  a07=(!a07);
  if (res[0]!=0) res[0][10]=a07;
  a07=arg[2]? arg[2][1] : 0;
  a09=(a09<a07);
  if (res[0]!=0) res[0][11]=a09;
  a09=(!a09);
  if (res[0]!=0) res[0][12]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f51(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s47;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_bogie_forward:(c[37],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f52(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a04=(a00-a01);
  a05=(a04/a00);
  a06=casadi_sq(a05);
  a07=arg[0]? arg[0][2] : 0;
  a08=arg[0]? arg[0][0] : 0;
  a09=(a08-a01);
  a10=arg[0]? arg[0][1] : 0;
  a09=(a09/a10);
  a10=asin(a09);
  a11=(a07-a10);
  a12=-3.1415926535897931e+00;
  a11=(a11+a12);
  a12=arg[1]? arg[1][6] : 0;
  a12=(a11+a12);
  a13=cos(a12);
  a14=arg[1]? arg[1][3] : 0;
  a15=(a13*a14);
  a16=(a06*a15);
  a17=1.;
  a18=(a02?a17:0);
  a19=casadi_sq(a04);
  a20=arg[0]? arg[0][3] : 0;
  a19=(a19/a20);
  a19=(a17-a19);
  a19=sqrt(a19);
  a19=(a03?a19:0);
  a18=(a18+a19);
  a19=(a18*a00);
  a20=(a19*a06);
  a16=(a16-a20);
  a16=(a03?a16:0);
  a16=(a03?a16:0);
  a20=casadi_sq(a18);
  a21=(a20*a15);
  a16=(a16+a21);
  a21=(a18*a20);
  a21=(a00*a21);
  a16=(a16-a21);
  a21=arg[1]? arg[1][2] : 0;
  a22=cos(a11);
  a22=(a21*a22);
  a23=(a06*a22);
  a23=(-a23);
  a23=(a03?a23:0);
  a23=(a03?a23:0);
  a16=(a16+a23);
  a23=(a20*a22);
  a16=(a16-a23);
  a23=arg[0]? arg[0][4] : 0;
  a23=(a16*a23);
  a24=arg[0]? arg[0][6] : 0;
  a25=arg[0]? arg[0][5] : 0;
  a25=(a16*a25);
  a26=(a24*a25);
  a26=(a23-a26);
  a27=arg[0]? arg[0][8] : 0;
  a28=arg[0]? arg[0][7] : 0;
  a29=arg[2]? arg[2][1] : 0;
  a30=(a22-a15);
  a29=(a29*a30);
  a28=(a28+a29);
  a30=arg[2]? arg[2][0] : 0;
  a13=(a13*a30);
  a13=(a13*a14);
  a28=(a28-a13);
  a30=(a27*a28);
  a31=(a03?a06:0);
  a31=(a03?a31:0);
  a31=(a31+a20);
  a30=(a30*a31);
  a32=arg[1]? arg[1][1] : 0;
  a30=(a30*a32);
  a26=(a26-a30);
  a19=(a15-a19);
  a19=(a19-a22);
  a30=(a18*a19);
  a33=(a03?a04:0);
  a11=(-a11);
  a34=sin(a11);
  a34=(a21*a34);
  a33=(a33+a34);
  a12=(-a12);
  a35=sin(a12);
  a36=(a35*a14);
  a33=(a33-a36);
  a37=(a05*a33);
  a37=(-a37);
  a37=(a03?a37:0);
  a30=(a30+a37);
  a37=(a17+a30);
  a38=arg[0]? arg[0][9] : 0;
  a19=(a05*a19);
  a19=(a03?a19:0);
  a33=(a18*a33);
  a19=(a19+a33);
  a19=(a05*a19);
  a33=(a38*a19);
  a33=(a03?a33:0);
  a39=(a18*a24);
  a33=(a33-a39);
  a37=(a37*a33);
  a33=(a18*a38);
  a40=(a05*a27);
  a40=(a40*a32);
  a40=(a03?a40:0);
  a40=(a30+a40);
  a40=(a33*a40);
  a37=(a37+a40);
  a30=(a38*a30);
  a30=(a24+a30);
  a19=(a19*a30);
  a19=(-a19);
  a19=(a03?a19:0);
  a37=(a37+a19);
  a19=(a18*a27);
  a19=(a19*a32);
  a30=-1.;
  a40=(a05*a38);
  a41=(a03?a40:0);
  a41=(a30+a41);
  a19=(a19*a41);
  a37=(a37-a19);
  a19=(a26/a37);
  if (res[0]!=0) res[0][0]=a19;
  a25=(a25*a38);
  a25=(a25-a23);
  a23=(a38*a31);
  a19=(a23*a28);
  a25=(a25+a19);
  a19=(a25/a37);
  if (res[0]!=0) res[0][1]=a19;
  a19=(a05*a28);
  a41=arg[0]? arg[0][10] : 0;
  a19=(a19*a41);
  a19=(-a19);
  a19=(a03?a19:0);
  a42=(a19/a37);
  if (res[0]!=0) res[0][2]=a42;
  a42=(a18*a41);
  a28=(a42*a28);
  a43=(a28/a37);
  a43=(-a43);
  if (res[0]!=0) res[0][3]=a43;
  a31=(a31*a27);
  a32=(a32*a31);
  a32=(a16+a32);
  a31=(a32/a37);
  a31=(-a31);
  if (res[1]!=0) res[1][0]=a31;
  a23=(a16+a23);
  a31=(a23/a37);
  if (res[1]!=0) res[1][1]=a31;
  a41=(a41*a05);
  a41=(-a41);
  a41=(a03?a41:0);
  a31=(a41/a37);
  if (res[1]!=0) res[1][2]=a31;
  a31=(a42/a37);
  a31=(-a31);
  if (res[1]!=0) res[1][3]=a31;
  a31=arg[0]? arg[0][11] : 0;
  a31=(a16*a31);
  a04=(a04*a20);
  a27=(a34*a06);
  a27=(a03?a27:0);
  a04=(a04+a27);
  a04=(a03?a04:0);
  a27=(a34*a20);
  a04=(a04+a27);
  a27=(a05*a06);
  a27=(a00*a27);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a04=(a04+a27);
  a27=(a36*a06);
  a27=(-a27);
  a27=(a03?a27:0);
  a27=(a03?a27:0);
  a04=(a04+a27);
  a27=(a36*a20);
  a04=(a04-a27);
  a27=(a24*a04);
  a43=(a31+a27);
  a44=(a43/a37);
  a44=(-a44);
  if (res[1]!=0) res[1][4]=a44;
  a38=(a38*a04);
  a31=(a38+a31);
  a04=(a31/a37);
  if (res[1]!=0) res[1][5]=a04;
  a24=(a05*a24);
  a04=(a36*a24);
  a44=(a34*a40);
  a04=(a04+a44);
  a44=arg[0]? arg[0][12] : 0;
  a45=(a06*a44);
  a45=(a03?a45:0);
  a04=(a04+a45);
  a04=(a03?a04:0);
  a44=(a44*a20);
  a04=(a04+a44);
  a44=(a33*a15);
  a04=(a04-a44);
  a44=(a39*a22);
  a04=(a04-a44);
  a44=(a36*a40);
  a44=(-a44);
  a44=(a03?a44:0);
  a04=(a04+a44);
  a44=(a34*a24);
  a44=(-a44);
  a44=(a03?a44:0);
  a04=(a04+a44);
  a44=arg[0]? arg[0][13] : 0;
  a06=(a06*a44);
  a06=(-a06);
  a06=(a03?a06:0);
  a06=(a03?a06:0);
  a04=(a04+a06);
  a06=(a33*a22);
  a04=(a04+a06);
  a44=(a44*a20);
  a04=(a04-a44);
  a44=(a39*a15);
  a04=(a04+a44);
  a44=(a04/a37);
  a44=(-a44);
  if (res[1]!=0) res[1][6]=a44;
  a20=(a40*a22);
  a20=(a03?a20:0);
  a06=(a36*a39);
  a45=(a34*a33);
  a06=(a06+a45);
  a20=(a20-a06);
  a06=(a24*a15);
  a06=(a03?a06:0);
  a20=(a20+a06);
  a36=(a36*a33);
  a20=(a20+a36);
  a39=(a34*a39);
  a20=(a20+a39);
  a40=(a40*a15);
  a40=(-a40);
  a40=(a03?a40:0);
  a20=(a20+a40);
  a24=(a24*a22);
  a24=(-a24);
  a24=(a03?a24:0);
  a20=(a20+a24);
  a24=(a20/a37);
  if (res[1]!=0) res[1][7]=a24;
  a40=arg[0]? arg[0][14] : 0;
  a16=(a16*a40);
  a27=(a16+a27);
  a40=(a27/a37);
  a40=(-a40);
  if (res[1]!=0) res[1][8]=a40;
  a38=(a38+a16);
  a16=(a38/a37);
  if (res[1]!=0) res[1][9]=a16;
  if (res[1]!=0) res[1][10]=a44;
  if (res[1]!=0) res[1][11]=a24;
  a24=0.;
  if (res[1]!=0) res[1][12]=a24;
  if (res[1]!=0) res[1][13]=a24;
  if (res[1]!=0) res[1][14]=a24;
  if (res[1]!=0) res[1][15]=a24;
  a44=arg[0]? arg[0][19] : 0;
  a16=arg[5]? arg[5][0] : 0;
  a40=arg[0]? arg[0][18] : 0;
  a39=arg[0]? arg[0][15] : 0;
  a07=(a10-a07);
  a39=(a39-a07);
  a36=arg[0]? arg[0][16] : 0;
  a39=(a39-a36);
  a36=arg[0]? arg[0][17] : 0;
  a36=(a39-a36);
  a33=arg[3]? arg[3][0] : 0;
  a36=(a36*a33);
  a40=(a40?a36:0);
  a16=(a16+a40);
  a40=casadi_fmax(a24,a16);
  a44=(a44?a40:0);
  a40=arg[0]? arg[0][20] : 0;
  a40=(a40?a16:0);
  a44=(a44+a40);
  if (res[2]!=0) res[2][0]=a44;
  a40=-1.5707963267948966e+00;
  a02=(a02?a40:0);
  a05=acos(a05);
  a05=(-a05);
  a03=(a03?a05:0);
  a02=(a02+a03);
  if (res[3]!=0) res[3][0]=a02;
  a03=arg[0]? arg[0][21] : 0;
  if (res[4]!=0) res[4][0]=a03;
  a03=arg[0]? arg[0][22] : 0;
  if (res[4]!=0) res[4][1]=a03;
  if (res[4]!=0) res[4][2]=a11;
  if (res[4]!=0) res[4][3]=a12;
  if (res[5]!=0) res[5][0]=a39;
  if (res[6]!=0) res[6][0]=a24;
  a01=(a01+a00);
  if (res[6]!=0) res[6][1]=a01;
  a39=arg[0]? arg[0][23] : 0;
  if (res[6]!=0) res[6][2]=a39;
  a12=arg[0]? arg[0][24] : 0;
  a01=(a01-a12);
  a08=(a08+a01);
  if (res[6]!=0) res[6][3]=a08;
  a08=arg[0]? arg[0][26] : 0;
  a12=arg[0]? arg[0][25] : 0;
  a11=(a12-a10);
  a03=cos(a11);
  a03=(a14*a03);
  a03=(a08-a03);
  a05=cos(a07);
  a05=(a21*a05);
  a05=(a03+a05);
  if (res[6]!=0) res[6][4]=a05;
  a11=sin(a11);
  a11=(a14*a11);
  a11=(a01+a11);
  a07=sin(a07);
  a21=(a21*a07);
  a21=(a11+a21);
  if (res[6]!=0) res[6][5]=a21;
  if (res[6]!=0) res[6][6]=a03;
  if (res[6]!=0) res[6][7]=a11;
  if (res[6]!=0) res[6][8]=a08;
  if (res[6]!=0) res[6][9]=a01;
  a01=arg[0]? arg[0][27] : 0;
  if (res[7]!=0) res[7][0]=a01;
  a10=(a10+a12);
  a10=(-a10);
  if (res[7]!=0) res[7][1]=a10;
  if (res[8]!=0) res[8][0]=a24;
  if (res[8]!=0) res[8][1]=a17;
  a10=arg[0]? arg[0][28] : 0;
  if (res[8]!=0) res[8][2]=a10;
  if (res[8]!=0) res[8][3]=a24;
  if (res[8]!=0) res[8][4]=a24;
  if (res[8]!=0) res[8][5]=a17;
  a10=arg[0]? arg[0][29] : 0;
  if (res[8]!=0) res[8][6]=a10;
  if (res[8]!=0) res[8][7]=a24;
  a10=sin(a02);
  a12=(-a10);
  if (res[8]!=0) res[8][8]=a12;
  a02=cos(a02);
  if (res[8]!=0) res[8][9]=a02;
  if (res[8]!=0) res[8][10]=a24;
  a15=(a15-a22);
  a22=(a10*a00);
  a15=(a15+a22);
  a22=(a02*a15);
  a01=(a02*a00);
  a01=(a01+a34);
  a14=(a14*a35);
  a01=(a01-a14);
  a14=(a10*a01);
  a22=(a22-a14);
  if (res[8]!=0) res[8][11]=a22;
  if (res[8]!=0) res[8][12]=a30;
  if (res[8]!=0) res[8][13]=a24;
  a22=arg[0]? arg[0][30] : 0;
  if (res[8]!=0) res[8][14]=a22;
  if (res[8]!=0) res[8][15]=a24;
  if (res[8]!=0) res[8][16]=a30;
  if (res[8]!=0) res[8][17]=a24;
  a30=arg[0]? arg[0][31] : 0;
  if (res[8]!=0) res[8][18]=a30;
  if (res[8]!=0) res[8][19]=a24;
  a30=(-a02);
  if (res[8]!=0) res[8][20]=a30;
  if (res[8]!=0) res[8][21]=a12;
  if (res[8]!=0) res[8][22]=a24;
  a10=(a10*a15);
  a02=(a02*a01);
  a10=(a10+a02);
  a10=(-a10);
  if (res[8]!=0) res[8][23]=a10;
  if (res[9]!=0) res[9][0]=a24;
  a10=arg[0]? arg[0][32] : 0;
  if (res[9]!=0) res[9][1]=a10;
  a10=arg[0]? arg[0][33] : 0;
  a10=(a44-a10);
  a02=arg[0]? arg[0][34] : 0;
  a10=(a10-a02);
  if (res[9]!=0) res[9][2]=a10;
  a10=arg[0]? arg[0][35] : 0;
  a44=(a44+a10);
  a44=(a44+a29);
  a13=(a13-a44);
  if (res[9]!=0) res[9][3]=a13;
  if (res[10]!=0) res[10][0]=a24;
  a13=(-a09);
  if (res[10]!=0) res[10][1]=a13;
  a18=casadi_fabs(a18);
  a00=(a00*a18);
  a18=(a05-a00);
  if (res[11]!=0) res[11][0]=a18;
  a05=(a05-a39);
  a05=(a05-a00);
  if (res[11]!=0) res[11][1]=a05;
  a09=casadi_fabs(a09);
  a09=(a09<=a17);
  a09=(!a09);
  a00=2.;
  a09=(a09?a00:0);
  a00=64.;
  a05=(a24<=a05);
  a18=(a24<=a18);
  a18=(a18?a17:0);
  a05=(a05?a18:0);
  a05=(a17-a05);
  a00=(a00*a05);
  a09=(a09+a00);
  a00=128.;
  a24=(a37!=a24);
  a37=casadi_fabs(a37);
  a05=casadi_inf;
  a37=(a37<a05);
  a20=casadi_fabs(a20);
  a20=(a20<a05);
  a04=casadi_fabs(a04);
  a04=(a04<a05);
  a38=casadi_fabs(a38);
  a38=(a38<a05);
  a27=casadi_fabs(a27);
  a27=(a27<a05);
  a31=casadi_fabs(a31);
  a31=(a31<a05);
  a43=casadi_fabs(a43);
  a43=(a43<a05);
  a42=casadi_fabs(a42);
  a42=(a42<a05);
  a41=casadi_fabs(a41);
  a41=(a41<a05);
  a23=casadi_fabs(a23);
  a23=(a23<a05);
  a32=casadi_fabs(a32);
  a32=(a32<a05);
  a28=casadi_fabs(a28);
  a28=(a28<a05);
  a19=casadi_fabs(a19);
  a19=(a19<a05);
  a25=casadi_fabs(a25);
  a25=(a25<a05);
  a26=casadi_fabs(a26);
  a26=(a26<a05);
  a26=(a26?a17:0);
  a25=(a25?a26:0);
  a19=(a19?a25:0);
  a28=(a28?a19:0);
  a32=(a32?a28:0);
  a23=(a23?a32:0);
  a41=(a41?a23:0);
  a42=(a42?a41:0);
  a43=(a43?a42:0);
  a31=(a31?a43:0);
  a31=(a04?a31:0);
  a31=(a20?a31:0);
  a27=(a27?a31:0);
  a38=(a38?a27:0);
  a04=(a04?a38:0);
  a20=(a20?a04:0);
  a37=(a37?a20:0);
  a24=(a24?a37:0);
  a17=(a17-a24);
  a00=(a00*a17);
  a09=(a09+a00);
  a00=arg[0]? arg[0][36] : 0;
  a09=(a09+a00);
  if (res[12]!=0) res[12][0]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f52(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s50;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_C_bogie_forward:(c[37x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f53(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=37;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f53(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s51;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_C_bogie_forward:(c[37x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f54(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f52(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=37;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f54(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_bogie_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_bogie_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s52;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 46;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 46*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_bogie_forward_consts:(geom[7],loads[3],spring[2])->(c[37]) */
static int casadi_f55(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a08=cos(a07);
  a08=(a06*a08);
  a08=(a05-a08);
  a09=casadi_sq(a08);
  a10=sin(a07);
  a11=casadi_sq(a10);
  a12=casadi_sq(a06);
  a11=(a11*a12);
  a09=(a09+a11);
  a09=sqrt(a09);
  if (res[0]!=0) res[0][1]=a09;
  a10=(a10*a06);
  a10=atan2(a10,a08);
  if (res[0]!=0) res[0][2]=a10;
  a08=arg[0]? arg[0][4] : 0;
  a09=casadi_sq(a08);
  if (res[0]!=0) res[0][3]=a09;
  a09=(a01-a02);
  a11=cos(a09);
  a12=arg[1]? arg[1][1] : 0;
  a13=(a11*a12);
  a13=(a13*a00);
  a14=cos(a02);
  a15=(a14*a12);
  a15=(a15*a03);
  a13=(a13+a15);
  if (res[0]!=0) res[0][4]=a13;
  a13=arg[1]? arg[1][0] : 0;
  a15=3.;
  a16=(a15*a12);
  a16=(a13+a16);
  if (res[0]!=0) res[0][5]=a16;
  a16=(a11*a00);
  if (res[0]!=0) res[0][6]=a16;
  a17=arg[1]? arg[1][2] : 0;
  a18=(a13*a17);
  if (res[0]!=0) res[0][7]=a18;
  if (res[0]!=0) res[0][8]=a11;
  a14=(a14*a03);
  if (res[0]!=0) res[0][9]=a14;
  a11=(a14-a16);
  if (res[0]!=0) res[0][10]=a11;
  a11=(-a02);
  a18=sin(a11);
  a18=(a03*a18);
  a18=(a08+a18);
  if (res[0]!=0) res[0][11]=a18;
  a14=(a14*a08);
  if (res[0]!=0) res[0][12]=a14;
  a16=(a16*a08);
  if (res[0]!=0) res[0][13]=a16;
  a09=sin(a09);
  a09=(a00*a09);
  a09=(a08+a09);
  if (res[0]!=0) res[0][14]=a09;
  a09=-3.1415926535897931e+00;
  a16=(a07+a09);
  if (res[0]!=0) res[0][15]=a16;
  if (res[0]!=0) res[0][16]=a02;
  a09=(a07+a09);
  a16=sin(a01);
  a16=(a16*a00);
  a16=(-a16);
  a14=cos(a01);
  a14=(a00*a14);
  a14=(a03-a14);
  a16=atan2(a16,a14);
  a14=(a16-a01);
  a14=sin(a14);
  a14=(a00*a14);
  a18=cos(a07);
  a18=(a06*a18);
  a05=(a05-a18);
  a18=casadi_sq(a05);
  a19=sin(a07);
  a20=casadi_sq(a19);
  a21=casadi_sq(a06);
  a20=(a20*a21);
  a18=(a18+a20);
  a18=sqrt(a18);
  a14=(a14/a18);
  a14=asin(a14);
  a19=(a19*a06);
  a19=atan2(a19,a05);
  a14=(a14-a19);
  a09=(a09-a14);
  a09=(a09-a16);
  if (res[0]!=0) res[0][17]=a09;
  a16=arg[2]? arg[2][0] : 0;
  a14=0.;
  a19=(a16==a14);
  a19=(!a19);
  if (res[0]!=0) res[0][18]=a19;
  a19=arg[2]? arg[2][1] : 0;
  a19=(a14<a19);
  if (res[0]!=0) res[0][19]=a19;
  a19=(!a19);
  if (res[0]!=0) res[0][20]=a19;
  if (res[0]!=0) res[0][21]=a11;
  a19=(-a04);
  if (res[0]!=0) res[0][22]=a19;
  a19=cos(a02);
  a19=(a03*a19);
  a04=cos(a04);
  a04=(a00*a04);
  a04=(a19-a04);
  if (res[0]!=0) res[0][23]=a04;
  a04=sin(a02);
  a04=(a03*a04);
  if (res[0]!=0) res[0][24]=a04;
  a10=(a10+a07);
  if (res[0]!=0) res[0][25]=a10;
  if (res[0]!=0) res[0][26]=a19;
  a19=3.1415926535897931e+00;
  a19=(a19-a02);
  if (res[0]!=0) res[0][27]=a19;
  a19=cos(a02);
  a19=(a03*a19);
  a10=(-a19);
  if (res[0]!=0) res[0][28]=a10;
  a01=(a01-a02);
  a02=cos(a01);
  a02=(a00*a02);
  a10=(-a02);
  if (res[0]!=0) res[0][29]=a10;
  a11=sin(a11);
  a03=(a03*a11);
  a03=(a08+a03);
  a03=(-a03);
  if (res[0]!=0) res[0][30]=a03;
  a01=sin(a01);
  a00=(a00*a01);
  a08=(a08+a00);
  a08=(-a08);
  if (res[0]!=0) res[0][31]=a08;
  a15=(a15*a12);
  a15=(a13+a15);
  if (res[0]!=0) res[0][32]=a15;
  a02=(a02*a12);
  if (res[0]!=0) res[0][33]=a02;
  a19=(a19*a12);
  if (res[0]!=0) res[0][34]=a19;
  a13=(a13*a17);
  if (res[0]!=0) res[0][35]=a13;
  a13=256.;
  a17=1.;
  a16=(a16==a14);
  a14=(a16?a17:0);
  a16=(!a16);
  a09=casadi_fabs(a09);
  a19=casadi_inf;
  a09=(a09<a19);
  a09=(a09?a17:0);
  a16=(a16?a09:0);
  a14=(a14+a16);
  a17=(a17-a14);
  a13=(a13*a17);
  if (res[0]!=0) res[0][36]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f55(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s50;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_bogie_forward:(c[25],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f56(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[5]? arg[5][0] : 0;
  a01=(a01-a02);
  a03=arg[0]? arg[0][1] : 0;
  a01=(a01/a03);
  a03=casadi_fabs(a01);
  a04=1.;
  a03=(a03<=a04);
  a03=(!a03);
  a05=2.;
  a03=(a03?a05:0);
  a05=64.;
  a06=0.;
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[1]? arg[1][3] : 0;
  a09=arg[0]? arg[0][2] : 0;
  a01=asin(a01);
  a09=(a09-a01);
  a09=cos(a09);
  a09=(a08*a09);
  a07=(a07-a09);
  a09=arg[1]? arg[1][2] : 0;
  a10=arg[0]? arg[0][4] : 0;
  a11=(a01-a10);
  a12=cos(a11);
  a12=(a09*a12);
  a07=(a07+a12);
  a12=arg[0]? arg[0][5] : 0;
  a12=(a07-a12);
  a13=arg[1]? arg[1][4] : 0;
  a14=(a13<=a02);
  a15=(a14?a04:0);
  a14=(!a14);
  a02=(a13-a02);
  a16=casadi_sq(a02);
  a17=arg[0]? arg[0][6] : 0;
  a16=(a16/a17);
  a16=(a04-a16);
  a16=sqrt(a16);
  a16=(a14?a16:0);
  a15=(a15+a16);
  a16=casadi_fabs(a15);
  a16=(a13*a16);
  a12=(a12-a16);
  a12=(a06<=a12);
  a07=(a07-a16);
  a07=(a06<=a07);
  a07=(a07?a04:0);
  a12=(a12?a07:0);
  a12=(a04-a12);
  a05=(a05*a12);
  a03=(a03+a05);
  a05=128.;
  a10=(a10-a01);
  a01=-3.1415926535897931e+00;
  a10=(a10+a01);
  a01=arg[1]? arg[1][6] : 0;
  a01=(a10+a01);
  a12=cos(a01);
  a07=(a12*a08);
  a16=(a15*a13);
  a17=(a07-a16);
  a18=cos(a10);
  a18=(a09*a18);
  a17=(a17-a18);
  a19=(a15*a17);
  a20=(a02/a13);
  a21=(a14?a02:0);
  a10=(-a10);
  a10=sin(a10);
  a09=(a09*a10);
  a21=(a21+a09);
  a01=(-a01);
  a01=sin(a01);
  a01=(a01*a08);
  a21=(a21-a01);
  a10=(a20*a21);
  a10=(-a10);
  a10=(a14?a10:0);
  a19=(a19+a10);
  a10=(a04+a19);
  a22=arg[0]? arg[0][7] : 0;
  a17=(a20*a17);
  a17=(a14?a17:0);
  a21=(a15*a21);
  a17=(a17+a21);
  a17=(a20*a17);
  a21=(a22*a17);
  a21=(a14?a21:0);
  a23=arg[0]? arg[0][8] : 0;
  a24=(a15*a23);
  a21=(a21-a24);
  a10=(a10*a21);
  a21=(a15*a22);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a20*a25);
  a27=arg[1]? arg[1][1] : 0;
  a26=(a26*a27);
  a26=(a14?a26:0);
  a26=(a19+a26);
  a26=(a21*a26);
  a10=(a10+a26);
  a19=(a22*a19);
  a19=(a23+a19);
  a17=(a17*a19);
  a17=(-a17);
  a17=(a14?a17:0);
  a10=(a10+a17);
  a17=(a15*a25);
  a17=(a17*a27);
  a19=-1.;
  a26=(a20*a22);
  a28=(a14?a26:0);
  a19=(a19+a28);
  a17=(a17*a19);
  a10=(a10-a17);
  a17=(a10!=a06);
  a19=casadi_fabs(a10);
  a28=casadi_inf;
  a19=(a19<a28);
  a29=(a26*a18);
  a29=(a14?a29:0);
  a30=(a01*a24);
  a31=(a09*a21);
  a30=(a30+a31);
  a29=(a29-a30);
  a30=(a20*a23);
  a31=(a30*a07);
  a31=(a14?a31:0);
  a29=(a29+a31);
  a31=(a01*a21);
  a29=(a29+a31);
  a31=(a09*a24);
  a29=(a29+a31);
  a31=(a26*a07);
  a31=(-a31);
  a31=(a14?a31:0);
  a29=(a29+a31);
  a31=(a30*a18);
  a31=(-a31);
  a31=(a14?a31:0);
  a29=(a29+a31);
  a31=casadi_fabs(a29);
  a31=(a31<a28);
  a32=(a01*a30);
  a33=(a09*a26);
  a32=(a32+a33);
  a33=casadi_sq(a20);
  a34=arg[0]? arg[0][10] : 0;
  a35=(a33*a34);
  a35=(a14?a35:0);
  a32=(a32+a35);
  a32=(a14?a32:0);
  a35=casadi_sq(a15);
  a34=(a34*a35);
  a32=(a32+a34);
  a34=(a21*a07);
  a32=(a32-a34);
  a34=(a24*a18);
  a32=(a32-a34);
  a26=(a01*a26);
  a26=(-a26);
  a26=(a14?a26:0);
  a32=(a32+a26);
  a30=(a09*a30);
  a30=(-a30);
  a30=(a14?a30:0);
  a32=(a32+a30);
  a30=arg[0]? arg[0][11] : 0;
  a26=(a33*a30);
  a26=(-a26);
  a26=(a14?a26:0);
  a26=(a14?a26:0);
  a32=(a32+a26);
  a21=(a21*a18);
  a32=(a32+a21);
  a30=(a30*a35);
  a32=(a32-a30);
  a24=(a24*a07);
  a32=(a32+a24);
  a24=casadi_fabs(a32);
  a24=(a24<a28);
  a02=(a02*a35);
  a30=(a09*a33);
  a30=(a14?a30:0);
  a02=(a02+a30);
  a02=(a14?a02:0);
  a09=(a09*a35);
  a02=(a02+a09);
  a09=(a20*a33);
  a09=(a13*a09);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a02=(a02+a09);
  a09=(a01*a33);
  a09=(-a09);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a02=(a02+a09);
  a01=(a01*a35);
  a02=(a02-a01);
  a01=(a22*a02);
  a09=(a33*a07);
  a16=(a16*a33);
  a09=(a09-a16);
  a09=(a14?a09:0);
  a09=(a14?a09:0);
  a16=(a35*a07);
  a09=(a09+a16);
  a16=(a15*a35);
  a13=(a13*a16);
  a09=(a09-a13);
  a13=(a33*a18);
  a13=(-a13);
  a13=(a14?a13:0);
  a13=(a14?a13:0);
  a09=(a09+a13);
  a13=(a35*a18);
  a09=(a09-a13);
  a13=arg[0]? arg[0][12] : 0;
  a13=(a09*a13);
  a16=(a01+a13);
  a30=casadi_fabs(a16);
  a30=(a30<a28);
  a02=(a23*a02);
  a13=(a13+a02);
  a21=casadi_fabs(a13);
  a21=(a21<a28);
  a26=arg[0]? arg[0][13] : 0;
  a26=(a09*a26);
  a01=(a01+a26);
  a34=casadi_fabs(a01);
  a34=(a34<a28);
  a26=(a26+a02);
  a02=casadi_fabs(a26);
  a02=(a02<a28);
  a36=arg[0]? arg[0][14] : 0;
  a37=(a15*a36);
  a38=casadi_fabs(a37);
  a38=(a38<a28);
  a39=(a36*a20);
  a40=(-a39);
  a40=(a14?a40:0);
  a40=casadi_fabs(a40);
  a40=(a40<a28);
  a33=(a14?a33:0);
  a33=(a14?a33:0);
  a33=(a33+a35);
  a35=(a22*a33);
  a41=(a09+a35);
  a42=casadi_fabs(a41);
  a42=(a42<a28);
  a43=(a33*a25);
  a43=(a27*a43);
  a43=(a09+a43);
  a44=casadi_fabs(a43);
  a44=(a44<a28);
  a45=arg[0]? arg[0][15] : 0;
  a46=arg[2]? arg[2][1] : 0;
  a18=(a18-a07);
  a46=(a46*a18);
  a45=(a45+a46);
  a46=arg[2]? arg[2][0] : 0;
  a12=(a12*a46);
  a12=(a12*a08);
  a45=(a45-a12);
  a12=(a37*a45);
  a08=casadi_fabs(a12);
  a08=(a08<a28);
  a46=(a20*a45);
  a46=(a46*a36);
  a46=(-a46);
  a46=(a14?a46:0);
  a36=casadi_fabs(a46);
  a36=(a36<a28);
  a18=arg[0]? arg[0][16] : 0;
  a18=(a09*a18);
  a22=(a18*a22);
  a07=arg[0]? arg[0][17] : 0;
  a09=(a09*a07);
  a22=(a22-a09);
  a35=(a35*a45);
  a22=(a22+a35);
  a35=casadi_fabs(a22);
  a35=(a35<a28);
  a23=(a23*a18);
  a09=(a09-a23);
  a25=(a25*a45);
  a25=(a25*a33);
  a25=(a25*a27);
  a09=(a09-a25);
  a25=casadi_fabs(a09);
  a25=(a25<a28);
  a25=(a25?a04:0);
  a35=(a35?a25:0);
  a36=(a36?a35:0);
  a08=(a08?a36:0);
  a44=(a44?a08:0);
  a42=(a42?a44:0);
  a40=(a40?a42:0);
  a38=(a38?a40:0);
  a02=(a02?a38:0);
  a34=(a34?a02:0);
  a34=(a24?a34:0);
  a34=(a31?a34:0);
  a21=(a21?a34:0);
  a30=(a30?a21:0);
  a24=(a24?a30:0);
  a31=(a31?a24:0);
  a19=(a19?a31:0);
  a17=(a17?a19:0);
  a04=(a04-a17);
  a05=(a05*a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][18] : 0;
  a03=(a03+a05);
  a05=(a03==a06);
  a05=(!a05);
  a04=casadi_nan;
  a05=(a05?a04:0);
  a04=(a00+a05);
  if (res[0]!=0) res[0][0]=a04;
  a17=arg[7]? arg[7][1] : 0;
  a19=(a17+a05);
  if (res[0]!=0) res[0][1]=a19;
  a31=(a29*a00);
  a24=arg[0]? arg[0][23] : 0;
  a30=arg[6]? arg[6][0] : 0;
  a21=arg[0]? arg[0][22] : 0;
  a34=arg[0]? arg[0][19] : 0;
  a34=(a34-a11);
  a11=arg[0]? arg[0][20] : 0;
  a34=(a34-a11);
  a11=arg[0]? arg[0][21] : 0;
  a34=(a34-a11);
  a11=arg[3]? arg[3][0] : 0;
  a34=(a34*a11);
  a21=(a21?a34:0);
  a30=(a30+a21);
  a21=casadi_fmax(a06,a30);
  a24=(a24?a21:0);
  a21=arg[0]? arg[0][24] : 0;
  a21=(a21?a30:0);
  a24=(a24+a21);
  a37=(a37*a24);
  a31=(a31-a37);
  a29=(a29*a17);
  a31=(a31+a29);
  a31=(a31-a12);
  a31=(a31/a10);
  a31=(a31+a05);
  if (res[0]!=0) res[0][2]=a31;
  a43=(a43*a24);
  a26=(a26*a00);
  a43=(a43+a26);
  a13=(a13*a17);
  a43=(a43+a13);
  a09=(a09-a43);
  a09=(a09/a10);
  a09=(a09+a05);
  if (res[1]!=0) res[1][0]=a09;
  a41=(a41*a24);
  a01=(a01*a00);
  a41=(a41+a01);
  a16=(a16*a17);
  a41=(a41+a16);
  a22=(a22+a41);
  a22=(a22/a10);
  a22=(a22+a05);
  if (res[1]!=0) res[1][1]=a22;
  a39=(a39*a24);
  a39=(-a39);
  a39=(a14?a39:0);
  a00=(a32*a00);
  a39=(a39-a00);
  a32=(a32*a17);
  a39=(a39-a32);
  a46=(a46+a39);
  a46=(a46/a10);
  a46=(a46+a05);
  a10=(a20*a46);
  a10=(a14?a10:0);
  a39=(a15*a31);
  a10=(a10+a39);
  if (res[1]!=0) res[1][2]=a10;
  a15=(a46*a15);
  a20=(a20*a31);
  a20=(-a20);
  a14=(a14?a20:0);
  a15=(a15+a14);
  if (res[2]!=0) res[2][0]=a15;
  if (res[3]!=0) res[3][0]=a24;
  a24=(a09<=a06);
  a24=(!a24);
  a15=arg[4]? arg[4][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a20=(a09*a14);
  a20=(a15+a20);
  a24=(a24?a20:0);
  a04=casadi_fabs(a04);
  a24=(a24-a04);
  if (res[4]!=0) res[4][0]=a24;
  if (res[4]!=0) res[4][1]=a09;
  a06=(a22<=a06);
  a06=(!a06);
  a04=(a22*a14);
  a15=(a15+a04);
  a06=(a06?a15:0);
  a19=casadi_fabs(a19);
  a06=(a06-a19);
  if (res[4]!=0) res[4][2]=a06;
  if (res[4]!=0) res[4][3]=a22;
  a14=(a46*a14);
  a31=casadi_fabs(a31);
  a14=(a14-a31);
  if (res[4]!=0) res[4][4]=a14;
  if (res[4]!=0) res[4][5]=a46;
  a24=casadi_fmin(a24,a09);
  a24=casadi_fmin(a24,a06);
  a24=casadi_fmin(a24,a22);
  a24=casadi_fmin(a24,a14);
  a24=casadi_fmin(a24,a46);
  a24=(a24+a05);
  if (res[5]!=0) res[5][0]=a24;
  if (res[6]!=0) res[6][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f56(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s53;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_C_bogie_forward:(c[25x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f57(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=25;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f57(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s54;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 47;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 47*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_C_bogie_forward:(c[25x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f58(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f56(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=25;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f58(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_bogie_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_C_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s55;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 47;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 47*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[25]) */
static int casadi_f59(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a08=cos(a07);
  a08=(a06*a08);
  a08=(a05-a08);
  a09=casadi_sq(a08);
  a10=sin(a07);
  a11=casadi_sq(a10);
  a12=casadi_sq(a06);
  a11=(a11*a12);
  a09=(a09+a11);
  a09=sqrt(a09);
  if (res[0]!=0) res[0][1]=a09;
  a10=(a10*a06);
  a10=atan2(a10,a08);
  a08=(a10+a07);
  if (res[0]!=0) res[0][2]=a08;
  a08=cos(a02);
  a08=(a03*a08);
  if (res[0]!=0) res[0][3]=a08;
  if (res[0]!=0) res[0][4]=a10;
  a04=cos(a04);
  a04=(a00*a04);
  a08=(a08-a04);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][4] : 0;
  a04=casadi_sq(a08);
  if (res[0]!=0) res[0][6]=a04;
  a04=cos(a02);
  a10=(a04*a03);
  if (res[0]!=0) res[0][7]=a10;
  a09=(a01-a02);
  a11=cos(a09);
  a12=(a11*a00);
  if (res[0]!=0) res[0][8]=a12;
  if (res[0]!=0) res[0][9]=a11;
  a13=(a10*a08);
  if (res[0]!=0) res[0][10]=a13;
  a13=(a12*a08);
  if (res[0]!=0) res[0][11]=a13;
  a09=sin(a09);
  a09=(a00*a09);
  a09=(a08+a09);
  if (res[0]!=0) res[0][12]=a09;
  a09=(-a02);
  a09=sin(a09);
  a09=(a03*a09);
  a08=(a08+a09);
  if (res[0]!=0) res[0][13]=a08;
  a10=(a10-a12);
  if (res[0]!=0) res[0][14]=a10;
  a10=arg[1]? arg[1][0] : 0;
  a12=arg[1]? arg[1][2] : 0;
  a12=(a10*a12);
  if (res[0]!=0) res[0][15]=a12;
  a12=3.;
  a08=arg[1]? arg[1][1] : 0;
  a12=(a12*a08);
  a10=(a10+a12);
  if (res[0]!=0) res[0][16]=a10;
  a11=(a11*a08);
  a11=(a11*a00);
  a04=(a04*a08);
  a04=(a04*a03);
  a11=(a11+a04);
  if (res[0]!=0) res[0][17]=a11;
  a11=256.;
  a04=1.;
  a08=arg[2]? arg[2][0] : 0;
  a10=0.;
  a12=(a08==a10);
  a09=(a12?a04:0);
  a12=(!a12);
  a13=-3.1415926535897931e+00;
  a14=(a07+a13);
  a15=sin(a01);
  a15=(a15*a00);
  a15=(-a15);
  a16=cos(a01);
  a16=(a00*a16);
  a03=(a03-a16);
  a15=atan2(a15,a03);
  a01=(a15-a01);
  a01=sin(a01);
  a00=(a00*a01);
  a01=cos(a07);
  a01=(a06*a01);
  a05=(a05-a01);
  a01=casadi_sq(a05);
  a03=sin(a07);
  a16=casadi_sq(a03);
  a17=casadi_sq(a06);
  a16=(a16*a17);
  a01=(a01+a16);
  a01=sqrt(a01);
  a00=(a00/a01);
  a00=asin(a00);
  a03=(a03*a06);
  a03=atan2(a03,a05);
  a00=(a00-a03);
  a14=(a14-a00);
  a14=(a14-a15);
  a15=casadi_fabs(a14);
  a00=casadi_inf;
  a15=(a15<a00);
  a15=(a15?a04:0);
  a12=(a12?a15:0);
  a09=(a09+a12);
  a04=(a04-a09);
  a11=(a11*a04);
  if (res[0]!=0) res[0][18]=a11;
  a07=(a07+a13);
  if (res[0]!=0) res[0][19]=a07;
  if (res[0]!=0) res[0][20]=a02;
  if (res[0]!=0) res[0][21]=a14;
  a08=(a08==a10);
  a08=(!a08);
  if (res[0]!=0) res[0][22]=a08;
  a08=arg[2]? arg[2][1] : 0;
  a10=(a10<a08);
  if (res[0]!=0) res[0][23]=a10;
  a10=(!a10);
  if (res[0]!=0) res[0][24]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f59(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s53;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_grip_limit_A_bogie_forward:(c[20],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f60(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57;
  a00=arg[0]? arg[0][17] : 0;
  a01=1.;
  a02=arg[0]? arg[0][10] : 0;
  a03=1.0000000000000000e-14;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a08=arg[0]? arg[0][1] : 0;
  a05=(a04-a05);
  a09=(a05/a04);
  a10=casadi_sq(a09);
  a11=arg[0]? arg[0][0] : 0;
  a12=(a10*a11);
  a13=(a08*a12);
  a13=(a07?a13:0);
  a13=(a07?a13:0);
  a06=(a06?a01:0);
  a14=casadi_sq(a05);
  a15=arg[0]? arg[0][2] : 0;
  a14=(a14/a15);
  a14=(a01-a14);
  a14=sqrt(a14);
  a14=(a07?a14:0);
  a06=(a06+a14);
  a14=casadi_sq(a06);
  a15=(a14*a11);
  a16=(a08*a15);
  a13=(a13+a16);
  a16=(a15*a05);
  a16=(a07?a16:0);
  a13=(a13+a16);
  a16=(a09*a10);
  a16=(a04*a16);
  a17=(a16*a11);
  a17=(a07?a17:0);
  a17=(a07?a17:0);
  a17=(a07?a17:0);
  a13=(a13+a17);
  a17=arg[0]? arg[0][3] : 0;
  a18=(a10*a17);
  a19=(a18*a08);
  a19=(-a19);
  a19=(a07?a19:0);
  a19=(a07?a19:0);
  a13=(a13+a19);
  a19=(a14*a17);
  a20=(a19*a08);
  a13=(a13-a20);
  a20=(a19*a05);
  a20=(-a20);
  a20=(a07?a20:0);
  a13=(a13+a20);
  a16=(a17*a16);
  a16=(-a16);
  a16=(a07?a16:0);
  a16=(a07?a16:0);
  a16=(a07?a16:0);
  a13=(a13+a16);
  a16=(a07?a12:0);
  a16=(a07?a16:0);
  a16=(a16+a15);
  a20=(-a18);
  a20=(a07?a20:0);
  a20=(a07?a20:0);
  a16=(a16+a20);
  a16=(a16-a19);
  a20=arg[0]? arg[0][4] : 0;
  a20=(a16*a20);
  a20=(a13-a20);
  a21=arg[0]? arg[0][5] : 0;
  a22=(a09*a21);
  a23=arg[0]? arg[0][6] : 0;
  a24=(a06*a04);
  a25=(a23+a24);
  a26=(a09*a25);
  a26=(a07?a26:0);
  a05=(a07?a05:0);
  a05=(a08+a05);
  a27=(a06*a05);
  a26=(a26-a27);
  a26=(a22*a26);
  a26=(-a26);
  a26=(a07?a26:0);
  a27=(a06*a21);
  a05=(a09*a05);
  a05=(a07?a05:0);
  a28=arg[0]? arg[0][7] : 0;
  a29=(a06*a28);
  a05=(a05-a29);
  a25=(a06*a25);
  a05=(a05+a25);
  a05=(a27*a05);
  a26=(a26-a05);
  a05=arg[0]? arg[0][8] : 0;
  a25=(a05*a10);
  a25=(a25*a21);
  a30=arg[1]? arg[1][1] : 0;
  a25=(a25*a30);
  a25=(a07?a25:0);
  a25=(a07?a25:0);
  a26=(a26+a25);
  a25=(a20/a26);
  a31=arg[8]? arg[8][0] : 0;
  a32=(a25*a31);
  a33=-1.;
  a32=(a32+a33);
  a34=(a10*a24);
  a35=(-a34);
  a35=(a07?a35:0);
  a35=(a07?a35:0);
  a36=(a06*a14);
  a36=(a04*a36);
  a35=(a35-a36);
  a37=(a10*a23);
  a38=(-a37);
  a38=(a07?a38:0);
  a38=(a07?a38:0);
  a35=(a35+a38);
  a38=(a14*a23);
  a35=(a35-a38);
  a10=(a10*a28);
  a10=(a07?a10:0);
  a10=(a07?a10:0);
  a35=(a35+a10);
  a14=(a14*a28);
  a35=(a35+a14);
  a14=arg[0]? arg[0][9] : 0;
  a10=(a35*a14);
  a39=(a10/a26);
  a40=(a31*a39);
  a40=(a33-a40);
  a41=(a32*a40);
  a42=casadi_fabs(a41);
  a03=(a03<a42);
  a02=(a02&&a03);
  a42=0.;
  a05=(a09*a05);
  a43=arg[0]? arg[0][11] : 0;
  a05=(a05*a43);
  a05=(a05*a21);
  a05=(a05*a30);
  a30=arg[0]? arg[0][12] : 0;
  a44=(a09*a30);
  a28=(a09*a28);
  a45=arg[0]? arg[0][13] : 0;
  a45=(a28*a45);
  a44=(a44+a45);
  a05=(a05-a44);
  a05=(a07?a05:0);
  a44=(a05/a26);
  a45=arg[9]? arg[9][0] : 0;
  a46=(a44*a45);
  a47=(a43*a29);
  a47=(a47*a21);
  a30=(a06*a30);
  a21=arg[0]? arg[0][14] : 0;
  a48=(a29*a21);
  a30=(a30+a48);
  a47=(a47-a30);
  a30=(a47/a26);
  a46=(a46-a30);
  a48=arg[0]? arg[0][15] : 0;
  a49=(a09*a48);
  a49=(a07?a49:0);
  a50=(a09*a08);
  a51=(a50*a11);
  a51=(a07?a51:0);
  a52=(a06*a23);
  a53=(a52*a17);
  a51=(a51-a53);
  a53=(a12*a04);
  a53=(a07?a53:0);
  a53=(a07?a53:0);
  a51=(a51+a53);
  a53=(a15*a04);
  a51=(a51+a53);
  a53=(a29*a11);
  a51=(a51-a53);
  a52=(a52*a11);
  a51=(a51+a52);
  a52=(a18*a04);
  a52=(-a52);
  a52=(a07?a52:0);
  a52=(a07?a52:0);
  a51=(a51+a52);
  a04=(a19*a04);
  a51=(a51-a04);
  a50=(a50*a17);
  a50=(-a50);
  a50=(a07?a50:0);
  a51=(a51+a50);
  a50=(a29*a17);
  a51=(a51+a50);
  a49=(a49-a51);
  a50=(a49/a26);
  a04=(a50*a45);
  a52=(a28*a17);
  a09=(a09*a23);
  a53=(a09*a11);
  a52=(a52+a53);
  a52=(a07?a52:0);
  a08=(a06*a08);
  a53=(a08*a11);
  a52=(a52-a53);
  a53=(a28*a11);
  a53=(-a53);
  a53=(a07?a53:0);
  a52=(a52+a53);
  a09=(a17*a09);
  a09=(-a09);
  a09=(a07?a09:0);
  a52=(a52+a09);
  a08=(a17*a08);
  a52=(a52+a08);
  a06=(a06*a48);
  a06=(a52+a06);
  a48=(a06/a26);
  a04=(a04-a48);
  a37=(a07?a37:0);
  a37=(a07?a37:0);
  a37=(a37+a38);
  a37=(a37+a36);
  a34=(a07?a34:0);
  a34=(a07?a34:0);
  a37=(a37+a34);
  a34=(a37*a14);
  a13=(a13-a34);
  a34=(a13/a26);
  a38=(a34*a31);
  a08=arg[4]? arg[4][0] : 0;
  a09=(a21*a35);
  a53=(a09/a26);
  a54=(a53*a31);
  a54=(a08+a54);
  a55=(a38*a54);
  a21=(a21*a37);
  a56=arg[0]? arg[0][16] : 0;
  a56=(a56*a16);
  a21=(a21+a56);
  a56=(a12*a23);
  a57=(a18*a24);
  a56=(a56-a57);
  a56=(a07?a56:0);
  a56=(a07?a56:0);
  a15=(a15*a23);
  a56=(a56+a15);
  a17=(a36*a17);
  a56=(a56-a17);
  a18=(a18*a23);
  a18=(-a18);
  a18=(a07?a18:0);
  a18=(a07?a18:0);
  a56=(a56+a18);
  a19=(a19*a23);
  a56=(a56-a19);
  a12=(a12*a24);
  a12=(a07?a12:0);
  a12=(a07?a12:0);
  a56=(a56+a12);
  a36=(a36*a11);
  a56=(a56+a36);
  a43=(a43*a56);
  a21=(a21-a43);
  a43=(a21/a26);
  a56=(a43*a31);
  a56=(a08+a56);
  a56=(a56*a40);
  a55=(a55-a56);
  a55=(a55/a41);
  a56=(a04*a55);
  a36=(a28*a14);
  a36=(a07?a36:0);
  a36=(a36-a51);
  a51=(a36/a26);
  a11=(a51*a45);
  a14=(a29*a14);
  a52=(a52+a14);
  a14=(a52/a26);
  a11=(a11-a14);
  a54=(a32*a54);
  a54=(a54/a41);
  a12=(a11*a54);
  a56=(a56-a12);
  a56=(a03?a56:0);
  a46=(a46+a56);
  a56=(a42<=a46);
  a56=(a56&&a01);
  a02=(a02&&a56);
  a56=(!a02);
  a12=(a01&&a56);
  a24=9.9999999999999998e-13;
  a28=(a28-a22);
  a28=(-a28);
  a07=(a07?a28:0);
  a28=(a07/a26);
  a45=(a28*a45);
  a27=(a27-a29);
  a29=(a27/a26);
  a45=(a45-a29);
  a22=casadi_fabs(a45);
  a22=casadi_fmax(a01,a22);
  a19=casadi_fabs(a04);
  a23=casadi_fabs(a11);
  a19=casadi_fmax(a19,a23);
  a22=casadi_fmax(a22,a19);
  a24=(a24*a22);
  a22=(a35/a26);
  a19=(a31*a22);
  a38=(a38*a19);
  a37=(a37-a16);
  a16=(a37/a26);
  a23=(a16*a31);
  a23=(a23*a40);
  a38=(a38-a23);
  a38=(a38/a41);
  a04=(a04*a38);
  a32=(a32*a19);
  a32=(a32/a41);
  a11=(a11*a32);
  a04=(a04-a11);
  a04=(a03?a04:0);
  a45=(a45+a04);
  a04=casadi_fabs(a45);
  a24=(a24<a04);
  a24=(a03&&a24);
  a12=(a12&&a24);
  a12=(a12&&a01);
  a04=(a42<a45);
  a04=(!a04);
  a04=(a12&&a04);
  a11=(!a04);
  a12=(a12&&a11);
  a46=(a46/a45);
  a41=(-a46);
  a41=(a24?a41:0);
  a41=(a12?a41:0);
  a19=(a41<a42);
  a00=(a00&&a19);
  a00=(!a00);
  a41=(a00?a41:0);
  a19=arg[0]? arg[0][18] : 0;
  a23=128.;
  a40=(a26!=a42);
  a26=casadi_fabs(a26);
  a18=casadi_inf;
  a26=(a26<a18);
  a52=casadi_fabs(a52);
  a52=(a52<a18);
  a10=casadi_fabs(a10);
  a10=(a10<a18);
  a13=casadi_fabs(a13);
  a13=(a13<a18);
  a36=casadi_fabs(a36);
  a36=(a36<a18);
  a06=casadi_fabs(a06);
  a06=(a06<a18);
  a20=casadi_fabs(a20);
  a20=(a20<a18);
  a49=casadi_fabs(a49);
  a49=(a49<a18);
  a27=casadi_fabs(a27);
  a27=(a27<a18);
  a35=casadi_fabs(a35);
  a35=(a35<a18);
  a37=casadi_fabs(a37);
  a37=(a37<a18);
  a07=casadi_fabs(a07);
  a07=(a07<a18);
  a47=casadi_fabs(a47);
  a47=(a47<a18);
  a09=casadi_fabs(a09);
  a09=(a09<a18);
  a21=casadi_fabs(a21);
  a21=(a21<a18);
  a05=casadi_fabs(a05);
  a05=(a05<a18);
  a05=(a05?a01:0);
  a21=(a21?a05:0);
  a09=(a09?a21:0);
  a47=(a47?a09:0);
  a07=(a07?a47:0);
  a37=(a37?a07:0);
  a35=(a35?a37:0);
  a27=(a27?a35:0);
  a49=(a49?a27:0);
  a20=(a20?a49:0);
  a06=(a06?a20:0);
  a36=(a36?a06:0);
  a13=(a13?a36:0);
  a10=(a10?a13:0);
  a52=(a52?a10:0);
  a26=(a26?a52:0);
  a40=(a40?a26:0);
  a40=(a01-a40);
  a23=(a23*a40);
  a19=(a19+a23);
  a23=arg[0]? arg[0][19] : 0;
  a19=(a19+a23);
  a23=(a19==a42);
  a40=(!a23);
  a26=casadi_nan;
  a26=(a40?a26:0);
  a41=(a41+a26);
  if (res[0]!=0) res[0][0]=a41;
  a55=(a03?a55:0);
  a38=(a38*a46);
  a38=(-a38);
  a38=(a03?a38:0);
  a38=(a24?a38:0);
  a38=(a55+a38);
  a38=(a12?a38:0);
  a41=(!a12);
  a55=(a02?a55:0);
  a55=(a41?a55:0);
  a38=(a38+a55);
  a55=(a38+a26);
  if (res[0]!=0) res[0][1]=a55;
  a54=(-a54);
  a54=(a03?a54:0);
  a32=(a32*a46);
  a03=(a03?a32:0);
  a03=(a24?a03:0);
  a03=(a54+a03);
  a03=(a12?a03:0);
  a02=(a02?a54:0);
  a02=(a41?a02:0);
  a03=(a03+a02);
  a02=(a03+a26);
  if (res[0]!=0) res[0][2]=a02;
  a28=(a28*a46);
  a28=(-a28);
  a28=(a24?a28:0);
  a28=(a12?a28:0);
  a28=(a00?a28:0);
  a50=(a50*a38);
  a28=(a28+a50);
  a51=(a51*a03);
  a28=(a28+a51);
  a44=(a44+a28);
  a28=(a44+a26);
  if (res[1]!=0) res[1][0]=a28;
  a16=(a16*a46);
  a16=(-a16);
  a16=(a24?a16:0);
  a16=(a12?a16:0);
  a16=(a00?a16:0);
  a25=(a25*a38);
  a16=(a16+a25);
  a34=(a34*a03);
  a16=(a16+a34);
  a43=(a43+a16);
  a16=(a43+a26);
  if (res[1]!=0) res[1][1]=a16;
  a22=(a22*a46);
  a22=(-a22);
  a22=(a24?a22:0);
  a22=(a12?a22:0);
  a22=(a00?a22:0);
  a39=(a39*a03);
  a22=(a22-a39);
  a53=(a53+a22);
  a22=(a53+a26);
  if (res[1]!=0) res[1][2]=a22;
  a29=(a29*a46);
  a29=(-a29);
  a29=(a24?a29:0);
  a29=(a12?a29:0);
  a29=(a00?a29:0);
  a48=(a48*a38);
  a29=(a29+a48);
  a14=(a14*a03);
  a29=(a29+a14);
  a30=(a30+a29);
  a29=(a30+a26);
  if (res[1]!=0) res[1][3]=a29;
  a29=arg[5]? arg[5][0] : 0;
  a14=arg[5]? arg[5][3] : 0;
  a14=(a14*a46);
  a14=(-a14);
  a14=(a24?a14:0);
  a14=(a12?a14:0);
  a14=(a00?a14:0);
  a29=(a29+a14);
  a14=(a29+a26);
  if (res[2]!=0) res[2][0]=a14;
  a14=arg[5]? arg[5][1] : 0;
  a48=arg[5]? arg[5][4] : 0;
  a48=(a48*a46);
  a48=(-a48);
  a48=(a24?a48:0);
  a48=(a12?a48:0);
  a48=(a00?a48:0);
  a14=(a14+a48);
  a48=(a14+a26);
  if (res[2]!=0) res[2][1]=a48;
  a48=arg[5]? arg[5][2] : 0;
  a22=arg[5]? arg[5][5] : 0;
  a22=(a22*a46);
  a22=(-a22);
  a24=(a24?a22:0);
  a12=(a12?a24:0);
  a00=(a00?a12:0);
  a48=(a48+a00);
  a26=(a48+a26);
  if (res[2]!=0) res[2][2]=a26;
  a45=(a04?a45:0);
  if (res[3]!=0) res[3][0]=a45;
  a04=(a04?a01:0);
  a01=2.;
  a56=(a56?a01:0);
  a41=(a41?a56:0);
  a11=(a11?a41:0);
  a04=(a04+a11);
  a11=(a04==a42);
  a29=(a42<a29);
  a14=(a42<a14);
  a29=(a29&&a14);
  a48=(a42<a48);
  a29=(a29&&a48);
  a48=-1.0000000000000001e-09;
  a14=(a48<=a38);
  a41=(a48<=a43);
  a43=(a31*a43);
  a43=(a08+a43);
  a56=1.0000000000000001e-09;
  a43=(a43+a56);
  a38=(a38<=a43);
  a43=(a48<=a03);
  a01=(a48<=a53);
  a31=(a31*a53);
  a08=(a08+a31);
  a08=(a08+a56);
  a03=(a03<=a08);
  a42=(a42<a44);
  a48=(a48<=a30);
  a48=(!a48);
  a30=8.;
  a48=(a48?a30:0);
  a48=(a42?a48:0);
  a42=(!a42);
  a30=7.;
  a42=(a42?a30:0);
  a48=(a48+a42);
  a48=(a03?a48:0);
  a03=(!a03);
  a42=6.;
  a03=(a03?a42:0);
  a48=(a48+a03);
  a48=(a01?a48:0);
  a01=(!a01);
  a03=5.;
  a01=(a01?a03:0);
  a48=(a48+a01);
  a48=(a43?a48:0);
  a43=(!a43);
  a01=4.;
  a43=(a43?a01:0);
  a48=(a48+a43);
  a48=(a38?a48:0);
  a38=(!a38);
  a38=(a38?a42:0);
  a48=(a48+a38);
  a48=(a41?a48:0);
  a41=(!a41);
  a41=(a41?a03:0);
  a48=(a48+a41);
  a48=(a14?a48:0);
  a14=(!a14);
  a14=(a14?a01:0);
  a48=(a48+a14);
  a48=(a29?a48:0);
  a29=(!a29);
  a14=3.;
  a29=(a29?a14:0);
  a48=(a48+a29);
  a48=(a11?a48:0);
  a11=(!a11);
  a11=(a11?a04:0);
  a48=(a48+a11);
  a23=(a23?a48:0);
  a40=(a40?a33:0);
  a23=(a23+a40);
  if (res[4]!=0) res[4][0]=a23;
  if (res[5]!=0) res[5][0]=a19;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f60(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_grip_limit_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_grip_limit_A_bogie_forward:(c[20x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f61(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f61(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_grip_limit_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_grip_limit_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_grip_limit_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_grip_limit_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_grip_limit_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_grip_limit_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_grip_limit_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_grip_limit_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_grip_limit_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s57;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_grip_limit_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 58;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 58*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_grip_limit_A_bogie_forward:(c[20x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f62(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f60(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f62(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_grip_limit_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_grip_limit_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_grip_limit_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_grip_limit_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_grip_limit_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_grip_limit_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_grip_limit_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_grip_limit_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_grip_limit_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s58;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_grip_limit_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 58;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 58*sizeof(casadi_real);
  return 0;
}

/* min_preload_grip_limit_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[20]) */
static int casadi_f63(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a00-a05);
  a04=atan2(a04,a05);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a09=arg[0]? arg[0][0] : 0;
  a10=cos(a07);
  a10=(a06*a10);
  a10=(a09-a10);
  a08=atan2(a08,a10);
  a10=(a08-a07);
  a10=sin(a10);
  a10=(a06*a10);
  a05=casadi_sq(a05);
  a02=casadi_sq(a02);
  a11=casadi_sq(a03);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=sqrt(a05);
  a10=(a10/a05);
  a05=asin(a10);
  a04=(a04-a05);
  a05=-3.1415926535897931e+00;
  a04=(a04+a05);
  a02=cos(a04);
  a02=(a00*a02);
  if (res[0]!=0) res[0][0]=a02;
  a11=(-a08);
  a11=sin(a11);
  a11=(a09*a11);
  if (res[0]!=0) res[0][1]=a11;
  a11=arg[0]? arg[0][4] : 0;
  a12=casadi_sq(a11);
  if (res[0]!=0) res[0][2]=a12;
  a12=(a04+a01);
  a13=cos(a12);
  a13=(a03*a13);
  if (res[0]!=0) res[0][3]=a13;
  a14=(a07-a08);
  a15=sin(a14);
  a15=(a06*a15);
  a15=(a11+a15);
  if (res[0]!=0) res[0][4]=a15;
  a02=(a02-a13);
  if (res[0]!=0) res[0][5]=a02;
  a08=cos(a08);
  a08=(a09*a08);
  if (res[0]!=0) res[0][6]=a08;
  a14=cos(a14);
  a16=(a14*a06);
  if (res[0]!=0) res[0][7]=a16;
  if (res[0]!=0) res[0][8]=a14;
  a04=(-a04);
  a04=sin(a04);
  a04=(a00*a04);
  a11=(a11+a04);
  a12=(-a12);
  a12=sin(a12);
  a12=(a03*a12);
  a11=(a11-a12);
  if (res[0]!=0) res[0][9]=a11;
  a11=1.;
  a12=arg[5]? arg[5][0] : 0;
  a04=0.;
  a14=(a12==a04);
  a14=(a11&&a14);
  if (res[0]!=0) res[0][10]=a14;
  a14=arg[1]? arg[1][0] : 0;
  a17=3.;
  a18=arg[1]? arg[1][1] : 0;
  a17=(a17*a18);
  a17=(a14+a17);
  if (res[0]!=0) res[0][11]=a17;
  a08=(a08*a18);
  a16=(a16*a18);
  a08=(a08+a16);
  a16=(a02*a08);
  if (res[0]!=0) res[0][12]=a16;
  a16=arg[1]? arg[1][2] : 0;
  a16=(a14*a16);
  a13=(a13*a14);
  a16=(a16-a13);
  a13=(a02*a18);
  a13=(a16+a13);
  if (res[0]!=0) res[0][13]=a13;
  a18=(a02*a18);
  a16=(a16+a18);
  if (res[0]!=0) res[0][14]=a16;
  a02=(a02*a15);
  if (res[0]!=0) res[0][15]=a02;
  if (res[0]!=0) res[0][16]=a08;
  a12=(a12==a04);
  if (res[0]!=0) res[0][17]=a12;
  a10=casadi_fabs(a10);
  a10=(a10<=a11);
  a10=(!a10);
  a12=2.;
  a10=(a10?a12:0);
  if (res[0]!=0) res[0][18]=a10;
  a10=256.;
  a12=arg[2]? arg[2][0] : 0;
  a12=(a12==a04);
  a04=(a12?a11:0);
  a12=(!a12);
  a05=(a01+a05);
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a02=cos(a07);
  a02=(a06*a02);
  a09=(a09-a02);
  a08=atan2(a08,a09);
  a07=(a08-a07);
  a07=sin(a07);
  a06=(a06*a07);
  a07=cos(a01);
  a07=(a03*a07);
  a00=(a00-a07);
  a07=casadi_sq(a00);
  a01=sin(a01);
  a09=casadi_sq(a01);
  a02=casadi_sq(a03);
  a09=(a09*a02);
  a07=(a07+a09);
  a07=sqrt(a07);
  a06=(a06/a07);
  a06=asin(a06);
  a01=(a01*a03);
  a01=atan2(a01,a00);
  a06=(a06-a01);
  a05=(a05-a06);
  a05=(a05-a08);
  a05=casadi_fabs(a05);
  a08=casadi_inf;
  a05=(a05<a08);
  a05=(a05?a11:0);
  a12=(a12?a05:0);
  a04=(a04+a12);
  a11=(a11-a04);
  a10=(a10*a11);
  if (res[0]!=0) res[0][19]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f63(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_A_bogie_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_grip_limit_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_static_limit_A_bogie_forward:(c[20],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f64(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69;
  a00=arg[0]? arg[0][15] : 0;
  a01=1.;
  a02=arg[0]? arg[0][14] : 0;
  a03=0.;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a05=(a04-a05);
  a08=(a05/a04);
  a09=arg[0]? arg[0][0] : 0;
  a10=(a08*a09);
  a11=arg[0]? arg[0][1] : 0;
  a10=(a10*a11);
  a12=arg[0]? arg[0][2] : 0;
  a10=(a10*a12);
  a13=arg[1]? arg[1][1] : 0;
  a10=(a10*a13);
  a14=arg[0]? arg[0][3] : 0;
  a15=(a08*a14);
  a16=arg[0]? arg[0][4] : 0;
  a17=(a08*a16);
  a18=arg[0]? arg[0][5] : 0;
  a18=(a17*a18);
  a15=(a15+a18);
  a10=(a10-a15);
  a10=(a07?a10:0);
  a15=(a08*a12);
  a18=arg[0]? arg[0][7] : 0;
  a06=(a06?a01:0);
  a19=casadi_sq(a05);
  a20=arg[0]? arg[0][6] : 0;
  a19=(a19/a20);
  a19=(a01-a19);
  a19=sqrt(a19);
  a19=(a07?a19:0);
  a06=(a06+a19);
  a19=(a06*a04);
  a20=(a18+a19);
  a21=(a08*a20);
  a21=(a07?a21:0);
  a22=arg[0]? arg[0][8] : 0;
  a23=(a07?a05:0);
  a23=(a22+a23);
  a24=(a06*a23);
  a21=(a21-a24);
  a21=(a15*a21);
  a21=(-a21);
  a21=(a07?a21:0);
  a24=(a06*a12);
  a23=(a08*a23);
  a23=(a07?a23:0);
  a25=(a06*a16);
  a23=(a23-a25);
  a20=(a06*a20);
  a23=(a23+a20);
  a23=(a24*a23);
  a21=(a21-a23);
  a23=casadi_sq(a08);
  a09=(a09*a23);
  a09=(a09*a12);
  a09=(a09*a13);
  a09=(a07?a09:0);
  a09=(a07?a09:0);
  a21=(a21+a09);
  a09=(a10/a21);
  a13=arg[9]? arg[9][0] : 0;
  a20=(a09*a13);
  a26=(a11*a25);
  a26=(a26*a12);
  a14=(a06*a14);
  a12=arg[0]? arg[0][9] : 0;
  a27=(a25*a12);
  a14=(a14+a27);
  a26=(a26-a14);
  a14=(a26/a21);
  a20=(a20-a14);
  a27=arg[0]? arg[0][10] : 0;
  a28=(a08*a27);
  a28=(a07?a28:0);
  a29=(a08*a22);
  a30=arg[0]? arg[0][11] : 0;
  a31=(a29*a30);
  a31=(a07?a31:0);
  a32=(a06*a18);
  a33=arg[0]? arg[0][12] : 0;
  a34=(a32*a33);
  a31=(a31-a34);
  a34=(a23*a30);
  a35=(a34*a04);
  a35=(a07?a35:0);
  a35=(a07?a35:0);
  a31=(a31+a35);
  a35=casadi_sq(a06);
  a36=(a35*a30);
  a37=(a36*a04);
  a31=(a31+a37);
  a37=(a25*a30);
  a31=(a31-a37);
  a32=(a32*a30);
  a31=(a31+a32);
  a32=(a23*a33);
  a37=(a32*a04);
  a37=(-a37);
  a37=(a07?a37:0);
  a37=(a07?a37:0);
  a31=(a31+a37);
  a37=(a35*a33);
  a38=(a37*a04);
  a31=(a31-a38);
  a29=(a29*a33);
  a29=(-a29);
  a29=(a07?a29:0);
  a31=(a31+a29);
  a29=(a25*a33);
  a31=(a31+a29);
  a28=(a28-a31);
  a29=(a28/a21);
  a38=(a29*a13);
  a39=(a17*a33);
  a40=(a08*a18);
  a41=(a40*a30);
  a39=(a39+a41);
  a39=(a07?a39:0);
  a41=(a06*a22);
  a42=(a41*a30);
  a39=(a39-a42);
  a42=(a17*a30);
  a42=(-a42);
  a42=(a07?a42:0);
  a39=(a39+a42);
  a40=(a33*a40);
  a40=(-a40);
  a40=(a07?a40:0);
  a39=(a39+a40);
  a41=(a33*a41);
  a39=(a39+a41);
  a27=(a06*a27);
  a27=(a39+a27);
  a41=(a27/a21);
  a38=(a38-a41);
  a40=arg[4]? arg[4][0] : 0;
  a42=arg[5]? arg[5][1] : 0;
  a43=arg[8]? arg[8][0] : 0;
  a44=(a42*a43);
  a44=(a40+a44);
  a45=(a38*a44);
  a46=arg[0]? arg[0][13] : 0;
  a47=(a17*a46);
  a47=(a07?a47:0);
  a47=(a47-a31);
  a31=(a47/a21);
  a48=(a31*a13);
  a49=(a25*a46);
  a39=(a39+a49);
  a49=(a39/a21);
  a48=(a48-a49);
  a50=arg[5]? arg[5][2] : 0;
  a51=(a50*a43);
  a51=(a40+a51);
  a52=(a48*a51);
  a45=(a45+a52);
  a20=(a20+a45);
  a45=(a03<=a20);
  a45=(a45&&a01);
  a02=(a02&&a45);
  a45=(!a02);
  a52=(a01&&a45);
  a53=9.9999999999999998e-13;
  a17=(a17-a15);
  a17=(-a17);
  a17=(a07?a17:0);
  a15=(a17/a21);
  a13=(a15*a13);
  a24=(a24-a25);
  a25=(a24/a21);
  a13=(a13-a25);
  a54=casadi_fabs(a13);
  a54=casadi_fmax(a01,a54);
  a55=casadi_fabs(a38);
  a56=casadi_fabs(a48);
  a55=casadi_fmax(a55,a56);
  a54=casadi_fmax(a54,a55);
  a53=(a53*a54);
  a54=arg[5]? arg[5][4] : 0;
  a55=(a43*a54);
  a38=(a38*a55);
  a56=arg[5]? arg[5][5] : 0;
  a57=(a43*a56);
  a48=(a48*a57);
  a38=(a38+a48);
  a13=(a13+a38);
  a38=casadi_fabs(a13);
  a53=(a53<a38);
  a53=(a01&&a53);
  a52=(a52&&a53);
  a52=(a52&&a01);
  a38=(a03<a13);
  a38=(!a38);
  a38=(a52&&a38);
  a48=(!a38);
  a52=(a52&&a48);
  a20=(a20/a13);
  a58=(-a20);
  a58=(a53?a58:0);
  a58=(a52?a58:0);
  a59=(a58<a03);
  a00=(a00&&a59);
  a00=(!a00);
  a58=(a00?a58:0);
  a59=arg[0]? arg[0][18] : 0;
  a60=128.;
  a61=(a21!=a03);
  a62=casadi_fabs(a21);
  a63=casadi_inf;
  a62=(a62<a63);
  a39=casadi_fabs(a39);
  a39=(a39<a63);
  a64=(a23*a19);
  a65=(-a64);
  a65=(a07?a65:0);
  a65=(a07?a65:0);
  a06=(a06*a35);
  a06=(a04*a06);
  a65=(a65-a06);
  a66=(a23*a18);
  a67=(-a66);
  a67=(a07?a67:0);
  a67=(a07?a67:0);
  a65=(a65+a67);
  a67=(a35*a18);
  a65=(a65-a67);
  a68=(a23*a16);
  a68=(a07?a68:0);
  a68=(a07?a68:0);
  a65=(a65+a68);
  a35=(a35*a16);
  a65=(a65+a35);
  a35=(a65*a46);
  a16=casadi_fabs(a35);
  a16=(a16<a63);
  a68=(a22*a34);
  a68=(a07?a68:0);
  a68=(a07?a68:0);
  a69=(a22*a36);
  a68=(a68+a69);
  a69=(a36*a05);
  a69=(a07?a69:0);
  a68=(a68+a69);
  a08=(a08*a23);
  a04=(a04*a08);
  a08=(a04*a30);
  a08=(a07?a08:0);
  a08=(a07?a08:0);
  a08=(a07?a08:0);
  a68=(a68+a08);
  a08=(a32*a22);
  a08=(-a08);
  a08=(a07?a08:0);
  a08=(a07?a08:0);
  a68=(a68+a08);
  a22=(a37*a22);
  a68=(a68-a22);
  a05=(a37*a05);
  a05=(-a05);
  a05=(a07?a05:0);
  a68=(a68+a05);
  a04=(a33*a04);
  a04=(-a04);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a68=(a68+a04);
  a66=(a07?a66:0);
  a66=(a07?a66:0);
  a66=(a66+a67);
  a66=(a66+a06);
  a64=(a07?a64:0);
  a64=(a07?a64:0);
  a66=(a66+a64);
  a46=(a66*a46);
  a46=(a68-a46);
  a64=casadi_fabs(a46);
  a64=(a64<a63);
  a47=casadi_fabs(a47);
  a47=(a47<a63);
  a27=casadi_fabs(a27);
  a27=(a27<a63);
  a67=(a07?a34:0);
  a67=(a07?a67:0);
  a67=(a67+a36);
  a04=(-a32);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a67=(a67+a04);
  a67=(a67-a37);
  a04=arg[0]? arg[0][16] : 0;
  a04=(a67*a04);
  a68=(a68-a04);
  a04=casadi_fabs(a68);
  a04=(a04<a63);
  a28=casadi_fabs(a28);
  a28=(a28<a63);
  a24=casadi_fabs(a24);
  a24=(a24<a63);
  a05=casadi_fabs(a65);
  a05=(a05<a63);
  a22=(a66-a67);
  a08=casadi_fabs(a22);
  a08=(a08<a63);
  a17=casadi_fabs(a17);
  a17=(a17<a63);
  a26=casadi_fabs(a26);
  a26=(a26<a63);
  a23=(a12*a65);
  a69=casadi_fabs(a23);
  a69=(a69<a63);
  a12=(a12*a66);
  a66=arg[0]? arg[0][17] : 0;
  a66=(a66*a67);
  a12=(a12+a66);
  a66=(a34*a18);
  a67=(a32*a19);
  a66=(a66-a67);
  a66=(a07?a66:0);
  a66=(a07?a66:0);
  a36=(a36*a18);
  a66=(a66+a36);
  a33=(a06*a33);
  a66=(a66-a33);
  a32=(a32*a18);
  a32=(-a32);
  a32=(a07?a32:0);
  a32=(a07?a32:0);
  a66=(a66+a32);
  a37=(a37*a18);
  a66=(a66-a37);
  a34=(a34*a19);
  a34=(a07?a34:0);
  a07=(a07?a34:0);
  a66=(a66+a07);
  a06=(a06*a30);
  a66=(a66+a06);
  a11=(a11*a66);
  a12=(a12-a11);
  a11=casadi_fabs(a12);
  a11=(a11<a63);
  a10=casadi_fabs(a10);
  a10=(a10<a63);
  a10=(a10?a01:0);
  a11=(a11?a10:0);
  a69=(a69?a11:0);
  a26=(a26?a69:0);
  a17=(a17?a26:0);
  a08=(a08?a17:0);
  a05=(a05?a08:0);
  a24=(a24?a05:0);
  a28=(a28?a24:0);
  a04=(a04?a28:0);
  a27=(a27?a04:0);
  a47=(a47?a27:0);
  a64=(a64?a47:0);
  a16=(a16?a64:0);
  a39=(a39?a16:0);
  a62=(a62?a39:0);
  a61=(a61?a62:0);
  a61=(a01-a61);
  a60=(a60*a61);
  a59=(a59+a60);
  a60=arg[0]? arg[0][19] : 0;
  a59=(a59+a60);
  a60=(a59==a03);
  a61=(!a60);
  a62=casadi_nan;
  a62=(a61?a62:0);
  a58=(a58+a62);
  if (res[0]!=0) res[0][0]=a58;
  a55=(a55*a20);
  a55=(-a55);
  a55=(a53?a55:0);
  a55=(a44+a55);
  a55=(a52?a55:0);
  a58=(!a52);
  a44=(a02?a44:0);
  a44=(a58?a44:0);
  a55=(a55+a44);
  a44=(a55+a62);
  if (res[0]!=0) res[0][1]=a44;
  a57=(a57*a20);
  a57=(-a57);
  a57=(a53?a57:0);
  a57=(a51+a57);
  a57=(a52?a57:0);
  a02=(a02?a51:0);
  a02=(a58?a02:0);
  a57=(a57+a02);
  a02=(a57+a62);
  if (res[0]!=0) res[0][2]=a02;
  a15=(a15*a20);
  a15=(-a15);
  a15=(a53?a15:0);
  a15=(a52?a15:0);
  a15=(a00?a15:0);
  a29=(a29*a55);
  a15=(a15+a29);
  a31=(a31*a57);
  a15=(a15+a31);
  a09=(a09+a15);
  a15=(a09+a62);
  if (res[1]!=0) res[1][0]=a15;
  a12=(a12/a21);
  a22=(a22/a21);
  a22=(a22*a20);
  a22=(-a22);
  a22=(a53?a22:0);
  a22=(a52?a22:0);
  a22=(a00?a22:0);
  a68=(a68/a21);
  a68=(a68*a55);
  a22=(a22+a68);
  a46=(a46/a21);
  a46=(a46*a57);
  a22=(a22+a46);
  a12=(a12+a22);
  a22=(a12+a62);
  if (res[1]!=0) res[1][1]=a22;
  a23=(a23/a21);
  a65=(a65/a21);
  a65=(a65*a20);
  a65=(-a65);
  a65=(a53?a65:0);
  a65=(a52?a65:0);
  a65=(a00?a65:0);
  a35=(a35/a21);
  a35=(a35*a57);
  a65=(a65-a35);
  a23=(a23+a65);
  a65=(a23+a62);
  if (res[1]!=0) res[1][2]=a65;
  a25=(a25*a20);
  a25=(-a25);
  a25=(a53?a25:0);
  a25=(a52?a25:0);
  a25=(a00?a25:0);
  a41=(a41*a55);
  a25=(a25+a41);
  a49=(a49*a57);
  a25=(a25+a49);
  a14=(a14+a25);
  a25=(a14+a62);
  if (res[1]!=0) res[1][3]=a25;
  a25=arg[5]? arg[5][0] : 0;
  a49=arg[5]? arg[5][3] : 0;
  a49=(a49*a20);
  a49=(-a49);
  a49=(a53?a49:0);
  a49=(a52?a49:0);
  a49=(a00?a49:0);
  a25=(a25+a49);
  a49=(a25+a62);
  if (res[2]!=0) res[2][0]=a49;
  a54=(a54*a20);
  a54=(-a54);
  a54=(a53?a54:0);
  a54=(a52?a54:0);
  a54=(a00?a54:0);
  a42=(a42+a54);
  a54=(a42+a62);
  if (res[2]!=0) res[2][1]=a54;
  a56=(a56*a20);
  a56=(-a56);
  a53=(a53?a56:0);
  a52=(a52?a53:0);
  a00=(a00?a52:0);
  a50=(a50+a00);
  a62=(a50+a62);
  if (res[2]!=0) res[2][2]=a62;
  a13=(a38?a13:0);
  if (res[3]!=0) res[3][0]=a13;
  a38=(a38?a01:0);
  a01=2.;
  a45=(a45?a01:0);
  a58=(a58?a45:0);
  a48=(a48?a58:0);
  a38=(a38+a48);
  a48=(a38==a03);
  a25=(a03<a25);
  a42=(a03<a42);
  a25=(a25&&a42);
  a50=(a03<a50);
  a25=(a25&&a50);
  a50=-1.0000000000000001e-09;
  a42=(a50<=a55);
  a58=(a50<=a12);
  a12=(a43*a12);
  a12=(a40+a12);
  a45=1.0000000000000001e-09;
  a12=(a12+a45);
  a55=(a55<=a12);
  a12=(a50<=a57);
  a01=(a50<=a23);
  a43=(a43*a23);
  a40=(a40+a43);
  a40=(a40+a45);
  a57=(a57<=a40);
  a03=(a03<a09);
  a50=(a50<=a14);
  a50=(!a50);
  a14=8.;
  a50=(a50?a14:0);
  a50=(a03?a50:0);
  a03=(!a03);
  a14=7.;
  a03=(a03?a14:0);
  a50=(a50+a03);
  a50=(a57?a50:0);
  a57=(!a57);
  a03=6.;
  a57=(a57?a03:0);
  a50=(a50+a57);
  a50=(a01?a50:0);
  a01=(!a01);
  a57=5.;
  a01=(a01?a57:0);
  a50=(a50+a01);
  a50=(a12?a50:0);
  a12=(!a12);
  a01=4.;
  a12=(a12?a01:0);
  a50=(a50+a12);
  a50=(a55?a50:0);
  a55=(!a55);
  a55=(a55?a03:0);
  a50=(a50+a55);
  a50=(a58?a50:0);
  a58=(!a58);
  a58=(a58?a57:0);
  a50=(a50+a58);
  a50=(a42?a50:0);
  a42=(!a42);
  a42=(a42?a01:0);
  a50=(a50+a42);
  a50=(a25?a50:0);
  a25=(!a25);
  a42=3.;
  a25=(a25?a42:0);
  a50=(a50+a25);
  a50=(a48?a50:0);
  a48=(!a48);
  a48=(a48?a38:0);
  a50=(a50+a48);
  a60=(a60?a50:0);
  a50=-1.;
  a61=(a61?a50:0);
  a60=(a60+a61);
  if (res[4]!=0) res[4][0]=a60;
  if (res[5]!=0) res[5][0]=a59;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f64(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_static_limit_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_static_limit_A_bogie_forward:(c[20x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f65(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f65(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_static_limit_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_static_limit_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_static_limit_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_static_limit_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_static_limit_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_static_limit_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_static_limit_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_static_limit_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_static_limit_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s57;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_static_limit_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 70;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 70*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_static_limit_A_bogie_forward:(c[20x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f66(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f64(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f66(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_static_limit_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_static_limit_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_static_limit_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_static_limit_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_static_limit_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_static_limit_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_static_limit_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_static_limit_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_static_limit_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s58;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_static_limit_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 70;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 70*sizeof(casadi_real);
  return 0;
}

/* min_preload_static_limit_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[20]) */
static int casadi_f67(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a01=(a01*a02);
  a01=(-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a00);
  a04=(a02*a04);
  a04=(a03-a04);
  a01=atan2(a01,a04);
  a04=(a00-a01);
  a05=cos(a04);
  if (res[0]!=0) res[0][0]=a05;
  a06=arg[1]? arg[1][0] : 0;
  a07=3.;
  a08=arg[1]? arg[1][1] : 0;
  a07=(a07*a08);
  a07=(a06+a07);
  if (res[0]!=0) res[0][1]=a07;
  a07=arg[0]? arg[0][2] : 0;
  a09=arg[0]? arg[0][6] : 0;
  a10=sin(a09);
  a11=arg[0]? arg[0][3] : 0;
  a12=(a10*a11);
  a13=cos(a09);
  a13=(a11*a13);
  a13=(a07-a13);
  a12=atan2(a12,a13);
  a14=(a01-a00);
  a14=sin(a14);
  a14=(a02*a14);
  a13=casadi_sq(a13);
  a10=casadi_sq(a10);
  a15=casadi_sq(a11);
  a10=(a10*a15);
  a13=(a13+a10);
  a13=sqrt(a13);
  a14=(a14/a13);
  a13=asin(a14);
  a12=(a12-a13);
  a13=-3.1415926535897931e+00;
  a12=(a12+a13);
  a10=cos(a12);
  a10=(a07*a10);
  a15=(a12+a09);
  a16=cos(a15);
  a16=(a11*a16);
  a17=(a10-a16);
  if (res[0]!=0) res[0][2]=a17;
  a18=cos(a01);
  a18=(a03*a18);
  a19=(a18*a08);
  a05=(a05*a02);
  a20=(a05*a08);
  a19=(a19+a20);
  a20=(a17*a19);
  if (res[0]!=0) res[0][3]=a20;
  if (res[0]!=0) res[0][4]=a05;
  a05=arg[1]? arg[1][2] : 0;
  a05=(a06*a05);
  a06=(a16*a06);
  a05=(a05-a06);
  a06=(a17*a08);
  a06=(a05+a06);
  if (res[0]!=0) res[0][5]=a06;
  a06=arg[0]? arg[0][4] : 0;
  a20=casadi_sq(a06);
  if (res[0]!=0) res[0][6]=a20;
  if (res[0]!=0) res[0][7]=a18;
  a01=(-a01);
  a01=sin(a01);
  a01=(a03*a01);
  if (res[0]!=0) res[0][8]=a01;
  a08=(a17*a08);
  a05=(a05+a08);
  if (res[0]!=0) res[0][9]=a05;
  a04=sin(a04);
  a04=(a02*a04);
  a04=(a06+a04);
  a17=(a17*a04);
  if (res[0]!=0) res[0][10]=a17;
  if (res[0]!=0) res[0][11]=a10;
  if (res[0]!=0) res[0][12]=a16;
  a12=(-a12);
  a12=sin(a12);
  a12=(a07*a12);
  a06=(a06+a12);
  a15=(-a15);
  a15=sin(a15);
  a15=(a11*a15);
  a06=(a06-a15);
  if (res[0]!=0) res[0][13]=a06;
  a06=1.;
  a15=arg[5]? arg[5][0] : 0;
  a12=0.;
  a16=(a15==a12);
  a16=(a06&&a16);
  a16=(a16&&a06);
  if (res[0]!=0) res[0][14]=a16;
  a15=(a15==a12);
  if (res[0]!=0) res[0][15]=a15;
  if (res[0]!=0) res[0][16]=a04;
  if (res[0]!=0) res[0][17]=a19;
  a14=casadi_fabs(a14);
  a14=(a14<=a06);
  a14=(!a14);
  a19=2.;
  a14=(a14?a19:0);
  if (res[0]!=0) res[0][18]=a14;
  a14=256.;
  a19=arg[2]? arg[2][0] : 0;
  a19=(a19==a12);
  a12=(a19?a06:0);
  a19=(!a19);
  a13=(a09+a13);
  a04=sin(a00);
  a04=(a04*a02);
  a04=(-a04);
  a15=cos(a00);
  a15=(a02*a15);
  a03=(a03-a15);
  a04=atan2(a04,a03);
  a00=(a04-a00);
  a00=sin(a00);
  a02=(a02*a00);
  a00=cos(a09);
  a00=(a11*a00);
  a07=(a07-a00);
  a00=casadi_sq(a07);
  a09=sin(a09);
  a03=casadi_sq(a09);
  a15=casadi_sq(a11);
  a03=(a03*a15);
  a00=(a00+a03);
  a00=sqrt(a00);
  a02=(a02/a00);
  a02=asin(a02);
  a09=(a09*a11);
  a09=atan2(a09,a07);
  a02=(a02-a09);
  a13=(a13-a02);
  a13=(a13-a04);
  a13=casadi_fabs(a13);
  a04=casadi_inf;
  a13=(a13<a04);
  a13=(a13?a06:0);
  a19=(a19?a13:0);
  a12=(a12+a19);
  a06=(a06-a12);
  a14=(a14*a06);
  if (res[0]!=0) res[0][19]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f67(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_A_bogie_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_static_limit_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_equal_A_bogie_forward:(c[21],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f68(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63;
  a00=arg[0]? arg[0][18] : 0;
  a01=1.;
  a02=arg[0]? arg[0][10] : 0;
  a03=1.0000000000000000e-14;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a08=arg[0]? arg[0][1] : 0;
  a05=(a04-a05);
  a09=(a05/a04);
  a10=casadi_sq(a09);
  a11=arg[0]? arg[0][0] : 0;
  a12=(a10*a11);
  a13=(a08*a12);
  a13=(a07?a13:0);
  a13=(a07?a13:0);
  a06=(a06?a01:0);
  a14=casadi_sq(a05);
  a15=arg[0]? arg[0][2] : 0;
  a14=(a14/a15);
  a14=(a01-a14);
  a14=sqrt(a14);
  a14=(a07?a14:0);
  a06=(a06+a14);
  a14=casadi_sq(a06);
  a15=(a14*a11);
  a16=(a08*a15);
  a13=(a13+a16);
  a16=(a15*a05);
  a16=(a07?a16:0);
  a13=(a13+a16);
  a16=(a09*a10);
  a16=(a04*a16);
  a17=(a16*a11);
  a17=(a07?a17:0);
  a17=(a07?a17:0);
  a17=(a07?a17:0);
  a13=(a13+a17);
  a17=arg[0]? arg[0][3] : 0;
  a18=(a10*a17);
  a19=(a18*a08);
  a19=(-a19);
  a19=(a07?a19:0);
  a19=(a07?a19:0);
  a13=(a13+a19);
  a19=(a14*a17);
  a20=(a19*a08);
  a13=(a13-a20);
  a20=(a19*a05);
  a20=(-a20);
  a20=(a07?a20:0);
  a13=(a13+a20);
  a16=(a17*a16);
  a16=(-a16);
  a16=(a07?a16:0);
  a16=(a07?a16:0);
  a16=(a07?a16:0);
  a13=(a13+a16);
  a16=arg[0]? arg[0][4] : 0;
  a20=(a10*a16);
  a21=(a07?a20:0);
  a21=(a07?a21:0);
  a22=(a14*a16);
  a21=(a21+a22);
  a23=(a06*a14);
  a23=(a04*a23);
  a21=(a21+a23);
  a24=(a06*a04);
  a25=(a10*a24);
  a26=(a07?a25:0);
  a26=(a07?a26:0);
  a21=(a21+a26);
  a26=arg[0]? arg[0][5] : 0;
  a27=(a21*a26);
  a27=(a13-a27);
  a28=arg[0]? arg[0][6] : 0;
  a29=(a09*a28);
  a30=(a16+a24);
  a31=(a09*a30);
  a31=(a07?a31:0);
  a05=(a07?a05:0);
  a05=(a08+a05);
  a32=(a06*a05);
  a31=(a31-a32);
  a31=(a29*a31);
  a31=(-a31);
  a31=(a07?a31:0);
  a32=(a06*a28);
  a05=(a09*a05);
  a05=(a07?a05:0);
  a33=arg[0]? arg[0][7] : 0;
  a34=(a06*a33);
  a05=(a05-a34);
  a30=(a06*a30);
  a05=(a05+a30);
  a05=(a32*a05);
  a31=(a31-a05);
  a05=arg[0]? arg[0][8] : 0;
  a30=(a05*a10);
  a30=(a30*a28);
  a35=arg[1]? arg[1][1] : 0;
  a30=(a30*a35);
  a30=(a07?a30:0);
  a30=(a07?a30:0);
  a31=(a31+a30);
  a30=(a27/a31);
  a36=arg[8]? arg[8][0] : 0;
  a37=(a30*a36);
  a38=(a07?a12:0);
  a38=(a07?a38:0);
  a38=(a38+a15);
  a39=(-a18);
  a39=(a07?a39:0);
  a39=(a07?a39:0);
  a38=(a38+a39);
  a38=(a38-a19);
  a39=arg[0]? arg[0][9] : 0;
  a39=(a38*a39);
  a13=(a13-a39);
  a39=(a13/a31);
  a40=(a39*a36);
  a41=-1.;
  a40=(a40+a41);
  a42=(a37+a40);
  a43=casadi_fabs(a42);
  a43=(a03<a43);
  a02=(a02&&a43);
  a44=0.;
  a05=(a09*a05);
  a45=arg[0]? arg[0][11] : 0;
  a05=(a05*a45);
  a05=(a05*a28);
  a05=(a05*a35);
  a35=arg[0]? arg[0][12] : 0;
  a46=(a09*a35);
  a47=(a09*a33);
  a48=arg[0]? arg[0][13] : 0;
  a48=(a47*a48);
  a46=(a46+a48);
  a05=(a05-a46);
  a05=(a07?a05:0);
  a46=(a05/a31);
  a48=arg[9]? arg[9][0] : 0;
  a49=(a46*a48);
  a50=(a45*a34);
  a50=(a50*a28);
  a35=(a06*a35);
  a28=arg[0]? arg[0][14] : 0;
  a51=(a34*a28);
  a35=(a35+a51);
  a50=(a50-a35);
  a35=(a50/a31);
  a49=(a49-a35);
  a51=arg[0]? arg[0][15] : 0;
  a52=(a09*a51);
  a52=(a07?a52:0);
  a53=(a09*a08);
  a54=(a53*a11);
  a54=(a07?a54:0);
  a55=(a06*a16);
  a56=(a55*a17);
  a54=(a54-a56);
  a56=(a12*a04);
  a56=(a07?a56:0);
  a56=(a07?a56:0);
  a54=(a54+a56);
  a56=(a15*a04);
  a54=(a54+a56);
  a56=(a34*a11);
  a54=(a54-a56);
  a55=(a55*a11);
  a54=(a54+a55);
  a55=(a18*a04);
  a55=(-a55);
  a55=(a07?a55:0);
  a55=(a07?a55:0);
  a54=(a54+a55);
  a04=(a19*a04);
  a54=(a54-a04);
  a53=(a53*a17);
  a53=(-a53);
  a53=(a07?a53:0);
  a54=(a54+a53);
  a53=(a34*a17);
  a54=(a54+a53);
  a52=(a52-a54);
  a53=(a52/a31);
  a04=(a53*a48);
  a55=(a47*a17);
  a09=(a09*a16);
  a56=(a09*a11);
  a55=(a55+a56);
  a55=(a07?a55:0);
  a08=(a06*a08);
  a56=(a08*a11);
  a55=(a55-a56);
  a56=(a47*a11);
  a56=(-a56);
  a56=(a07?a56:0);
  a55=(a55+a56);
  a09=(a17*a09);
  a09=(-a09);
  a09=(a07?a09:0);
  a55=(a55+a09);
  a08=(a17*a08);
  a55=(a55+a08);
  a06=(a06*a51);
  a06=(a55+a06);
  a51=(a06/a31);
  a04=(a04-a51);
  a08=arg[4]? arg[4][0] : 0;
  a09=(a28*a21);
  a56=arg[0]? arg[0][16] : 0;
  a56=(a56*a38);
  a09=(a09+a56);
  a56=(a12*a16);
  a57=(a18*a24);
  a56=(a56-a57);
  a56=(a07?a56:0);
  a56=(a07?a56:0);
  a15=(a15*a16);
  a56=(a56+a15);
  a17=(a23*a17);
  a56=(a56-a17);
  a18=(a18*a16);
  a18=(-a18);
  a18=(a07?a18:0);
  a18=(a07?a18:0);
  a56=(a56+a18);
  a19=(a19*a16);
  a56=(a56-a19);
  a12=(a12*a24);
  a12=(a07?a12:0);
  a12=(a07?a12:0);
  a56=(a56+a12);
  a11=(a23*a11);
  a56=(a56+a11);
  a45=(a45*a56);
  a09=(a09-a45);
  a45=(a09/a31);
  a56=(a45*a36);
  a56=(a08+a56);
  a11=(a56/a42);
  a12=(a04*a11);
  a24=(a47*a26);
  a24=(a07?a24:0);
  a24=(a24-a54);
  a54=(a24/a31);
  a19=(a54*a48);
  a16=(a34*a26);
  a55=(a55+a16);
  a16=(a55/a31);
  a19=(a19-a16);
  a18=(a19*a11);
  a12=(a12+a18);
  a12=(-a12);
  a12=(a43?a12:0);
  a12=(a49+a12);
  a18=(a44<=a12);
  a17=-1.0000000000000001e-09;
  a25=(-a25);
  a25=(a07?a25:0);
  a25=(a07?a25:0);
  a25=(a25-a23);
  a20=(-a20);
  a20=(a07?a20:0);
  a20=(a07?a20:0);
  a25=(a25+a20);
  a25=(a25-a22);
  a10=(a10*a33);
  a10=(a07?a10:0);
  a10=(a07?a10:0);
  a25=(a25+a10);
  a14=(a14*a33);
  a25=(a25+a14);
  a28=(a28*a25);
  a14=(a28/a31);
  a33=(a14*a36);
  a33=(a08+a33);
  a26=(a25*a26);
  a10=(a26/a31);
  a22=(a36*a10);
  a22=(a41-a22);
  a20=(a22*a11);
  a20=(-a20);
  a20=(a43?a20:0);
  a20=(a33+a20);
  a20=(a17<=a20);
  a18=(a18&&a20);
  a02=(a02&&a18);
  a18=(!a02);
  a20=(a01&&a18);
  a23=9.9999999999999998e-13;
  a47=(a47-a29);
  a47=(-a47);
  a07=(a07?a47:0);
  a47=(a07/a31);
  a48=(a47*a48);
  a32=(a32-a34);
  a34=(a32/a31);
  a48=(a48-a34);
  a29=casadi_fabs(a48);
  a29=casadi_fmax(a01,a29);
  a15=casadi_fabs(a04);
  a57=casadi_fabs(a19);
  a15=casadi_fmax(a15,a57);
  a29=casadi_fmax(a29,a15);
  a23=(a23*a29);
  a21=(a21-a38);
  a38=(a21/a31);
  a29=(a38*a36);
  a42=(a29/a42);
  a15=(a04*a42);
  a57=(a19*a42);
  a15=(a15+a57);
  a15=(-a15);
  a15=(a43?a15:0);
  a15=(a48+a15);
  a57=casadi_fabs(a15);
  a57=(a23<a57);
  a57=(a43&&a57);
  a58=(a20&&a57);
  a59=(a25/a31);
  a60=(a36*a59);
  a12=(a12/a15);
  a61=(a60*a12);
  a61=(-a61);
  a61=(a57?a61:0);
  a11=(-a11);
  a11=(a43?a11:0);
  a42=(a42*a12);
  a43=(a43?a42:0);
  a43=(a57?a43:0);
  a43=(a11+a43);
  a42=(a22*a43);
  a61=(a61+a42);
  a61=(a33+a61);
  a61=(a17<=a61);
  a58=(a58&&a61);
  a61=(!a58);
  a20=(a20&&a61);
  a61=arg[0]? arg[0][17] : 0;
  a61=(a20&&a61);
  a42=casadi_fabs(a22);
  a03=(a03<a42);
  a61=(a61&&a03);
  a33=(a33/a22);
  a42=(a04*a33);
  a62=(a19*a33);
  a42=(a42+a62);
  a42=(-a42);
  a42=(a03?a42:0);
  a49=(a49+a42);
  a42=(a44<=a49);
  a62=(a40*a33);
  a63=(a37*a33);
  a62=(a62+a63);
  a62=(-a62);
  a62=(a03?a62:0);
  a62=(a56+a62);
  a62=(a17<=a62);
  a42=(a42&&a62);
  a61=(a61&&a42);
  a42=(!a61);
  a20=(a20&&a42);
  a60=(a60/a22);
  a04=(a04*a60);
  a19=(a19*a60);
  a04=(a04+a19);
  a04=(-a04);
  a04=(a03?a04:0);
  a48=(a48+a04);
  a04=casadi_fabs(a48);
  a23=(a23<a04);
  a23=(a03&&a23);
  a20=(a20&&a23);
  a49=(a49/a48);
  a29=(a29*a49);
  a29=(-a29);
  a29=(a23?a29:0);
  a33=(-a33);
  a33=(a03?a33:0);
  a60=(a60*a49);
  a03=(a03?a60:0);
  a03=(a23?a03:0);
  a03=(a33+a03);
  a40=(a40*a03);
  a29=(a29+a40);
  a37=(a37*a03);
  a29=(a29+a37);
  a56=(a56+a29);
  a56=(a17<=a56);
  a20=(a20&&a56);
  a56=(a44<a48);
  a56=(!a56);
  a56=(a20&&a56);
  a29=(!a56);
  a20=(a20&&a29);
  a49=(-a49);
  a23=(a23?a49:0);
  a23=(a20?a23:0);
  a49=(!a20);
  a37=(a44<a15);
  a37=(!a37);
  a37=(a58&&a37);
  a40=(!a37);
  a58=(a58&&a40);
  a12=(-a12);
  a57=(a57?a12:0);
  a57=(a58?a57:0);
  a57=(a42?a57:0);
  a57=(a49?a57:0);
  a23=(a23+a57);
  a57=(a23<a44);
  a00=(a00&&a57);
  a00=(!a00);
  a57=(a00?a23:0);
  a12=arg[0]? arg[0][19] : 0;
  a60=128.;
  a04=(a31!=a44);
  a31=casadi_fabs(a31);
  a19=casadi_inf;
  a31=(a31<a19);
  a55=casadi_fabs(a55);
  a55=(a55<a19);
  a26=casadi_fabs(a26);
  a26=(a26<a19);
  a27=casadi_fabs(a27);
  a27=(a27<a19);
  a24=casadi_fabs(a24);
  a24=(a24<a19);
  a06=casadi_fabs(a06);
  a06=(a06<a19);
  a13=casadi_fabs(a13);
  a13=(a13<a19);
  a52=casadi_fabs(a52);
  a52=(a52<a19);
  a32=casadi_fabs(a32);
  a32=(a32<a19);
  a25=casadi_fabs(a25);
  a25=(a25<a19);
  a21=casadi_fabs(a21);
  a21=(a21<a19);
  a07=casadi_fabs(a07);
  a07=(a07<a19);
  a50=casadi_fabs(a50);
  a50=(a50<a19);
  a28=casadi_fabs(a28);
  a28=(a28<a19);
  a09=casadi_fabs(a09);
  a09=(a09<a19);
  a05=casadi_fabs(a05);
  a05=(a05<a19);
  a05=(a05?a01:0);
  a09=(a09?a05:0);
  a28=(a28?a09:0);
  a50=(a50?a28:0);
  a07=(a07?a50:0);
  a21=(a21?a07:0);
  a25=(a25?a21:0);
  a32=(a32?a25:0);
  a52=(a52?a32:0);
  a13=(a13?a52:0);
  a06=(a06?a13:0);
  a24=(a24?a06:0);
  a27=(a27?a24:0);
  a26=(a26?a27:0);
  a55=(a55?a26:0);
  a31=(a31?a55:0);
  a04=(a04?a31:0);
  a04=(a01-a04);
  a60=(a60*a04);
  a12=(a12+a60);
  a60=arg[0]? arg[0][20] : 0;
  a12=(a12+a60);
  a60=(a12==a44);
  a04=(!a60);
  a31=casadi_nan;
  a31=(a04?a31:0);
  a57=(a57+a31);
  if (res[0]!=0) res[0][0]=a57;
  a20=(a20?a03:0);
  a61=(a61?a33:0);
  a43=(a58?a43:0);
  a58=(!a58);
  a02=(a02?a11:0);
  a02=(a58?a02:0);
  a43=(a43+a02);
  a43=(a42?a43:0);
  a61=(a61+a43);
  a61=(a49?a61:0);
  a20=(a20+a61);
  a61=(a20+a31);
  if (res[0]!=0) res[0][1]=a61;
  if (res[0]!=0) res[0][2]=a61;
  a47=(a47*a23);
  a47=(a00?a47:0);
  a53=(a53*a20);
  a47=(a47+a53);
  a54=(a54*a20);
  a47=(a47+a54);
  a46=(a46+a47);
  a47=(a46+a31);
  if (res[1]!=0) res[1][0]=a47;
  a38=(a38*a23);
  a38=(a00?a38:0);
  a39=(a39*a20);
  a38=(a38+a39);
  a30=(a30*a20);
  a38=(a38+a30);
  a45=(a45+a38);
  a38=(a45+a31);
  if (res[1]!=0) res[1][1]=a38;
  a59=(a59*a23);
  a59=(a00?a59:0);
  a10=(a10*a20);
  a59=(a59-a10);
  a14=(a14+a59);
  a59=(a14+a31);
  if (res[1]!=0) res[1][2]=a59;
  a34=(a34*a23);
  a34=(a00?a34:0);
  a51=(a51*a20);
  a34=(a34+a51);
  a16=(a16*a20);
  a34=(a34+a16);
  a35=(a35+a34);
  a34=(a35+a31);
  if (res[1]!=0) res[1][3]=a34;
  a34=arg[5]? arg[5][0] : 0;
  a16=arg[5]? arg[5][3] : 0;
  a16=(a16*a23);
  a16=(a00?a16:0);
  a34=(a34+a16);
  a16=(a34+a31);
  if (res[2]!=0) res[2][0]=a16;
  a16=arg[5]? arg[5][1] : 0;
  a51=arg[5]? arg[5][4] : 0;
  a51=(a51*a23);
  a51=(a00?a51:0);
  a16=(a16+a51);
  a51=(a16+a31);
  if (res[2]!=0) res[2][1]=a51;
  a51=arg[5]? arg[5][2] : 0;
  a59=arg[5]? arg[5][5] : 0;
  a59=(a59*a23);
  a00=(a00?a59:0);
  a51=(a51+a00);
  a31=(a51+a31);
  if (res[2]!=0) res[2][2]=a31;
  a48=(a56?a48:0);
  a15=(a37?a15:0);
  a15=(a29?a15:0);
  a48=(a48+a15);
  if (res[3]!=0) res[3][0]=a48;
  a56=(a56?a01:0);
  a37=(a37?a01:0);
  a01=2.;
  a18=(a18?a01:0);
  a58=(a58?a18:0);
  a40=(a40?a58:0);
  a37=(a37+a40);
  a42=(a42?a37:0);
  a49=(a49?a42:0);
  a29=(a29?a49:0);
  a56=(a56+a29);
  a29=(a56==a44);
  a34=(a44<a34);
  a16=(a44<a16);
  a34=(a34&&a16);
  a51=(a44<a51);
  a34=(a34&&a51);
  a51=(a17<=a20);
  a16=(a17<=a45);
  a45=(a36*a45);
  a45=(a08+a45);
  a49=1.0000000000000001e-09;
  a45=(a45+a49);
  a45=(a20<=a45);
  a42=(a17<=a14);
  a36=(a36*a14);
  a08=(a08+a36);
  a08=(a08+a49);
  a20=(a20<=a08);
  a44=(a44<a46);
  a17=(a17<=a35);
  a17=(!a17);
  a35=8.;
  a17=(a17?a35:0);
  a17=(a44?a17:0);
  a44=(!a44);
  a35=7.;
  a44=(a44?a35:0);
  a17=(a17+a44);
  a17=(a20?a17:0);
  a20=(!a20);
  a44=6.;
  a20=(a20?a44:0);
  a17=(a17+a20);
  a17=(a42?a17:0);
  a42=(!a42);
  a20=5.;
  a42=(a42?a20:0);
  a17=(a17+a42);
  a17=(a51?a17:0);
  a42=(!a51);
  a35=4.;
  a42=(a42?a35:0);
  a17=(a17+a42);
  a17=(a45?a17:0);
  a45=(!a45);
  a45=(a45?a44:0);
  a17=(a17+a45);
  a17=(a16?a17:0);
  a16=(!a16);
  a16=(a16?a20:0);
  a17=(a17+a16);
  a51=(a51?a17:0);
  a51=(a51+a42);
  a51=(a34?a51:0);
  a34=(!a34);
  a42=3.;
  a34=(a34?a42:0);
  a51=(a51+a34);
  a51=(a29?a51:0);
  a29=(!a29);
  a29=(a29?a56:0);
  a51=(a51+a29);
  a60=(a60?a51:0);
  a04=(a04?a41:0);
  a60=(a60+a04);
  if (res[4]!=0) res[4][0]=a60;
  if (res[5]!=0) res[5][0]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f68(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_equal_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_equal_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s44;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_equal_A_bogie_forward:(c[21x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f69(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=21;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f69(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_equal_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_equal_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_equal_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_equal_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_equal_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_equal_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_equal_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_equal_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_equal_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s45;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_equal_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 64;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 64*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_equal_A_bogie_forward:(c[21x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f70(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f68(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=21;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f70(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_equal_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_equal_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_equal_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_equal_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_equal_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_equal_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_equal_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_equal_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_equal_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s46;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_equal_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 64;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 64*sizeof(casadi_real);
  return 0;
}

/* min_preload_equal_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[21]) */
static int casadi_f71(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a00-a05);
  a04=atan2(a04,a05);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a09=arg[0]? arg[0][0] : 0;
  a10=cos(a07);
  a10=(a06*a10);
  a10=(a09-a10);
  a08=atan2(a08,a10);
  a10=(a08-a07);
  a10=sin(a10);
  a10=(a06*a10);
  a05=casadi_sq(a05);
  a02=casadi_sq(a02);
  a11=casadi_sq(a03);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=sqrt(a05);
  a10=(a10/a05);
  a05=asin(a10);
  a04=(a04-a05);
  a05=-3.1415926535897931e+00;
  a04=(a04+a05);
  a02=cos(a04);
  a02=(a00*a02);
  if (res[0]!=0) res[0][0]=a02;
  a11=(-a08);
  a11=sin(a11);
  a11=(a09*a11);
  if (res[0]!=0) res[0][1]=a11;
  a11=arg[0]? arg[0][4] : 0;
  a12=casadi_sq(a11);
  if (res[0]!=0) res[0][2]=a12;
  a12=(a04+a01);
  a13=cos(a12);
  a13=(a03*a13);
  if (res[0]!=0) res[0][3]=a13;
  a14=cos(a08);
  a14=(a09*a14);
  if (res[0]!=0) res[0][4]=a14;
  a04=(-a04);
  a04=sin(a04);
  a04=(a00*a04);
  a04=(a11+a04);
  a12=(-a12);
  a12=sin(a12);
  a12=(a03*a12);
  a04=(a04-a12);
  if (res[0]!=0) res[0][5]=a04;
  a02=(a02-a13);
  if (res[0]!=0) res[0][6]=a02;
  a08=(a07-a08);
  a04=cos(a08);
  a12=(a04*a06);
  if (res[0]!=0) res[0][7]=a12;
  if (res[0]!=0) res[0][8]=a04;
  a08=sin(a08);
  a08=(a06*a08);
  a11=(a11+a08);
  if (res[0]!=0) res[0][9]=a11;
  a08=1.;
  a04=arg[5]? arg[5][0] : 0;
  a15=0.;
  a16=(a04==a15);
  a16=(a08&&a16);
  if (res[0]!=0) res[0][10]=a16;
  a16=arg[1]? arg[1][0] : 0;
  a17=3.;
  a18=arg[1]? arg[1][1] : 0;
  a17=(a17*a18);
  a17=(a16+a17);
  if (res[0]!=0) res[0][11]=a17;
  a14=(a14*a18);
  a12=(a12*a18);
  a14=(a14+a12);
  a12=(a02*a14);
  if (res[0]!=0) res[0][12]=a12;
  a12=arg[1]? arg[1][2] : 0;
  a12=(a16*a12);
  a13=(a13*a16);
  a12=(a12-a13);
  a13=(a02*a18);
  a13=(a12+a13);
  if (res[0]!=0) res[0][13]=a13;
  a18=(a02*a18);
  a12=(a12+a18);
  if (res[0]!=0) res[0][14]=a12;
  a02=(a02*a11);
  if (res[0]!=0) res[0][15]=a02;
  if (res[0]!=0) res[0][16]=a14;
  a14=(a04==a15);
  if (res[0]!=0) res[0][17]=a14;
  a04=(a04==a15);
  if (res[0]!=0) res[0][18]=a04;
  a10=casadi_fabs(a10);
  a10=(a10<=a08);
  a10=(!a10);
  a04=2.;
  a10=(a10?a04:0);
  if (res[0]!=0) res[0][19]=a10;
  a10=256.;
  a04=arg[2]? arg[2][0] : 0;
  a04=(a04==a15);
  a15=(a04?a08:0);
  a04=(!a04);
  a05=(a01+a05);
  a14=sin(a07);
  a14=(a14*a06);
  a14=(-a14);
  a02=cos(a07);
  a02=(a06*a02);
  a09=(a09-a02);
  a14=atan2(a14,a09);
  a07=(a14-a07);
  a07=sin(a07);
  a06=(a06*a07);
  a07=cos(a01);
  a07=(a03*a07);
  a00=(a00-a07);
  a07=casadi_sq(a00);
  a01=sin(a01);
  a09=casadi_sq(a01);
  a02=casadi_sq(a03);
  a09=(a09*a02);
  a07=(a07+a09);
  a07=sqrt(a07);
  a06=(a06/a07);
  a06=asin(a06);
  a01=(a01*a03);
  a01=atan2(a01,a00);
  a06=(a06-a01);
  a05=(a05-a06);
  a05=(a05-a14);
  a05=casadi_fabs(a05);
  a14=casadi_inf;
  a05=(a05<a14);
  a05=(a05?a08:0);
  a04=(a04?a05:0);
  a15=(a15+a04);
  a08=(a08-a15);
  a10=(a10*a08);
  if (res[0]!=0) res[0][20]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f71(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_equal_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_A_bogie_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_equal_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s44;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_rear_only_A_bogie_forward:(c[20],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f72(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66;
  a00=arg[0]? arg[0][15] : 0;
  a01=1.;
  a02=arg[0]? arg[0][7] : 0;
  a03=1.0000000000000000e-14;
  a04=-1.;
  a05=arg[8]? arg[8][0] : 0;
  a06=arg[1]? arg[1][4] : 0;
  a07=arg[7]? arg[7][0] : 0;
  a08=(a06<=a07);
  a09=(!a08);
  a07=(a06-a07);
  a10=(a07/a06);
  a11=casadi_sq(a10);
  a08=(a08?a01:0);
  a12=casadi_sq(a07);
  a13=arg[0]? arg[0][0] : 0;
  a12=(a12/a13);
  a12=(a01-a12);
  a12=sqrt(a12);
  a12=(a09?a12:0);
  a08=(a08+a12);
  a12=(a08*a06);
  a13=(a11*a12);
  a14=(-a13);
  a14=(a09?a14:0);
  a14=(a09?a14:0);
  a15=casadi_sq(a08);
  a16=(a08*a15);
  a16=(a06*a16);
  a14=(a14-a16);
  a17=arg[0]? arg[0][1] : 0;
  a18=(a11*a17);
  a19=(-a18);
  a19=(a09?a19:0);
  a19=(a09?a19:0);
  a14=(a14+a19);
  a19=(a15*a17);
  a14=(a14-a19);
  a20=arg[0]? arg[0][2] : 0;
  a21=(a11*a20);
  a21=(a09?a21:0);
  a21=(a09?a21:0);
  a14=(a14+a21);
  a21=(a15*a20);
  a14=(a14+a21);
  a21=arg[0]? arg[0][3] : 0;
  a22=(a14*a21);
  a23=arg[0]? arg[0][4] : 0;
  a24=(a10*a23);
  a25=(a17+a12);
  a26=(a10*a25);
  a26=(a09?a26:0);
  a27=arg[0]? arg[0][5] : 0;
  a28=(a09?a07:0);
  a28=(a27+a28);
  a29=(a08*a28);
  a26=(a26-a29);
  a26=(a24*a26);
  a26=(-a26);
  a26=(a09?a26:0);
  a29=(a08*a23);
  a28=(a10*a28);
  a28=(a09?a28:0);
  a30=(a08*a20);
  a28=(a28-a30);
  a25=(a08*a25);
  a28=(a28+a25);
  a28=(a29*a28);
  a26=(a26-a28);
  a28=arg[0]? arg[0][6] : 0;
  a25=(a28*a11);
  a25=(a25*a23);
  a31=arg[1]? arg[1][1] : 0;
  a25=(a25*a31);
  a25=(a09?a25:0);
  a25=(a09?a25:0);
  a26=(a26+a25);
  a25=(a22/a26);
  a32=(a05*a25);
  a32=(a04-a32);
  a33=casadi_fabs(a32);
  a03=(a03<a33);
  a02=(a02&&a03);
  a33=0.;
  a28=(a10*a28);
  a34=arg[0]? arg[0][8] : 0;
  a28=(a28*a34);
  a28=(a28*a23);
  a28=(a28*a31);
  a31=arg[0]? arg[0][9] : 0;
  a35=(a10*a31);
  a20=(a10*a20);
  a36=arg[0]? arg[0][10] : 0;
  a36=(a20*a36);
  a35=(a35+a36);
  a28=(a28-a35);
  a28=(a09?a28:0);
  a35=(a28/a26);
  a36=arg[9]? arg[9][0] : 0;
  a37=(a35*a36);
  a38=(a34*a30);
  a38=(a38*a23);
  a31=(a08*a31);
  a23=arg[0]? arg[0][11] : 0;
  a39=(a30*a23);
  a31=(a31+a39);
  a38=(a38-a31);
  a31=(a38/a26);
  a37=(a37-a31);
  a39=(a20*a21);
  a39=(a09?a39:0);
  a40=(a10*a27);
  a41=arg[0]? arg[0][12] : 0;
  a42=(a40*a41);
  a42=(a09?a42:0);
  a43=(a08*a17);
  a44=arg[0]? arg[0][13] : 0;
  a45=(a43*a44);
  a42=(a42-a45);
  a45=(a11*a41);
  a46=(a45*a06);
  a46=(a09?a46:0);
  a46=(a09?a46:0);
  a42=(a42+a46);
  a46=(a15*a41);
  a47=(a46*a06);
  a42=(a42+a47);
  a47=(a30*a41);
  a42=(a42-a47);
  a43=(a43*a41);
  a42=(a42+a43);
  a43=(a11*a44);
  a47=(a43*a06);
  a47=(-a47);
  a47=(a09?a47:0);
  a47=(a09?a47:0);
  a42=(a42+a47);
  a15=(a15*a44);
  a47=(a15*a06);
  a42=(a42-a47);
  a40=(a40*a44);
  a40=(-a40);
  a40=(a09?a40:0);
  a42=(a42+a40);
  a40=(a30*a44);
  a42=(a42+a40);
  a39=(a39-a42);
  a40=(a39/a26);
  a47=(a40*a36);
  a48=(a20*a44);
  a49=(a10*a17);
  a50=(a49*a41);
  a48=(a48+a50);
  a48=(a09?a48:0);
  a50=(a08*a27);
  a51=(a50*a41);
  a48=(a48-a51);
  a51=(a20*a41);
  a51=(-a51);
  a51=(a09?a51:0);
  a48=(a48+a51);
  a49=(a44*a49);
  a49=(-a49);
  a49=(a09?a49:0);
  a48=(a48+a49);
  a50=(a44*a50);
  a48=(a48+a50);
  a50=(a30*a21);
  a50=(a48+a50);
  a49=(a50/a26);
  a47=(a47-a49);
  a51=arg[4]? arg[4][0] : 0;
  a52=(a23*a14);
  a53=(a52/a26);
  a54=(a53*a05);
  a54=(a51+a54);
  a54=(a54/a32);
  a55=(a47*a54);
  a55=(-a55);
  a55=(a03?a55:0);
  a37=(a37+a55);
  a55=(a33<=a37);
  a55=(a55&&a01);
  a02=(a02&&a55);
  a55=(!a02);
  a56=(a01&&a55);
  a57=9.9999999999999998e-13;
  a20=(a20-a24);
  a20=(-a20);
  a20=(a09?a20:0);
  a24=(a20/a26);
  a58=(a24*a36);
  a29=(a29-a30);
  a30=(a29/a26);
  a58=(a58-a30);
  a59=casadi_fabs(a58);
  a59=casadi_fmax(a01,a59);
  a60=arg[0]? arg[0][14] : 0;
  a61=(a10*a60);
  a61=(a09?a61:0);
  a61=(a61-a42);
  a42=(a61/a26);
  a42=(a42*a36);
  a08=(a08*a60);
  a48=(a48+a08);
  a08=(a48/a26);
  a42=(a42-a08);
  a42=casadi_fabs(a42);
  a08=casadi_fabs(a47);
  a42=casadi_fmax(a42,a08);
  a59=casadi_fmax(a59,a42);
  a57=(a57*a59);
  a59=(a14/a26);
  a42=(a05*a59);
  a42=(a42/a32);
  a47=(a47*a42);
  a47=(-a47);
  a47=(a03?a47:0);
  a58=(a58+a47);
  a47=casadi_fabs(a58);
  a57=(a57<a47);
  a57=(a03&&a57);
  a56=(a56&&a57);
  a56=(a56&&a01);
  a47=(a33<a58);
  a47=(!a47);
  a47=(a56&&a47);
  a32=(!a47);
  a56=(a56&&a32);
  a37=(a37/a58);
  a08=(-a37);
  a08=(a57?a08:0);
  a08=(a56?a08:0);
  a60=(a08<a33);
  a00=(a00&&a60);
  a00=(!a00);
  a08=(a00?a08:0);
  a60=arg[0]? arg[0][18] : 0;
  a36=128.;
  a62=(a26!=a33);
  a63=casadi_fabs(a26);
  a64=casadi_inf;
  a63=(a63<a64);
  a50=casadi_fabs(a50);
  a50=(a50<a64);
  a22=casadi_fabs(a22);
  a22=(a22<a64);
  a65=(a27*a45);
  a65=(a09?a65:0);
  a65=(a09?a65:0);
  a66=(a27*a46);
  a65=(a65+a66);
  a66=(a46*a07);
  a66=(a09?a66:0);
  a65=(a65+a66);
  a10=(a10*a11);
  a06=(a06*a10);
  a10=(a06*a41);
  a10=(a09?a10:0);
  a10=(a09?a10:0);
  a10=(a09?a10:0);
  a65=(a65+a10);
  a10=(a43*a27);
  a10=(-a10);
  a10=(a09?a10:0);
  a10=(a09?a10:0);
  a65=(a65+a10);
  a27=(a15*a27);
  a65=(a65-a27);
  a07=(a15*a07);
  a07=(-a07);
  a07=(a09?a07:0);
  a65=(a65+a07);
  a06=(a44*a06);
  a06=(-a06);
  a06=(a09?a06:0);
  a06=(a09?a06:0);
  a06=(a09?a06:0);
  a65=(a65+a06);
  a18=(a09?a18:0);
  a18=(a09?a18:0);
  a18=(a18+a19);
  a18=(a18+a16);
  a13=(a09?a13:0);
  a13=(a09?a13:0);
  a18=(a18+a13);
  a21=(a18*a21);
  a21=(a65-a21);
  a13=casadi_fabs(a21);
  a13=(a13<a64);
  a39=casadi_fabs(a39);
  a39=(a39<a64);
  a48=casadi_fabs(a48);
  a48=(a48<a64);
  a19=(a09?a45:0);
  a19=(a09?a19:0);
  a19=(a19+a46);
  a06=(-a43);
  a06=(a09?a06:0);
  a06=(a09?a06:0);
  a19=(a19+a06);
  a19=(a19-a15);
  a06=arg[0]? arg[0][16] : 0;
  a06=(a19*a06);
  a65=(a65-a06);
  a65=casadi_fabs(a65);
  a65=(a65<a64);
  a61=casadi_fabs(a61);
  a61=(a61<a64);
  a29=casadi_fabs(a29);
  a29=(a29<a64);
  a14=casadi_fabs(a14);
  a14=(a14<a64);
  a06=(a18-a19);
  a07=casadi_fabs(a06);
  a07=(a07<a64);
  a20=casadi_fabs(a20);
  a20=(a20<a64);
  a38=casadi_fabs(a38);
  a38=(a38<a64);
  a52=casadi_fabs(a52);
  a52=(a52<a64);
  a23=(a23*a18);
  a18=arg[0]? arg[0][17] : 0;
  a18=(a18*a19);
  a23=(a23+a18);
  a18=(a45*a17);
  a19=(a43*a12);
  a18=(a18-a19);
  a18=(a09?a18:0);
  a18=(a09?a18:0);
  a46=(a46*a17);
  a18=(a18+a46);
  a44=(a16*a44);
  a18=(a18-a44);
  a43=(a43*a17);
  a43=(-a43);
  a43=(a09?a43:0);
  a43=(a09?a43:0);
  a18=(a18+a43);
  a15=(a15*a17);
  a18=(a18-a15);
  a45=(a45*a12);
  a45=(a09?a45:0);
  a09=(a09?a45:0);
  a18=(a18+a09);
  a16=(a16*a41);
  a18=(a18+a16);
  a34=(a34*a18);
  a23=(a23-a34);
  a34=casadi_fabs(a23);
  a34=(a34<a64);
  a28=casadi_fabs(a28);
  a28=(a28<a64);
  a28=(a28?a01:0);
  a34=(a34?a28:0);
  a52=(a52?a34:0);
  a38=(a38?a52:0);
  a20=(a20?a38:0);
  a07=(a07?a20:0);
  a14=(a14?a07:0);
  a29=(a29?a14:0);
  a61=(a61?a29:0);
  a65=(a65?a61:0);
  a48=(a48?a65:0);
  a39=(a39?a48:0);
  a13=(a13?a39:0);
  a22=(a22?a13:0);
  a50=(a50?a22:0);
  a63=(a63?a50:0);
  a62=(a62?a63:0);
  a62=(a01-a62);
  a36=(a36*a62);
  a60=(a60+a36);
  a36=arg[0]? arg[0][19] : 0;
  a60=(a60+a36);
  a36=(a60==a33);
  a62=(!a36);
  a63=casadi_nan;
  a63=(a62?a63:0);
  a08=(a08+a63);
  if (res[0]!=0) res[0][0]=a08;
  if (res[0]!=0) res[0][1]=a63;
  a54=(-a54);
  a54=(a03?a54:0);
  a42=(a42*a37);
  a03=(a03?a42:0);
  a03=(a57?a03:0);
  a03=(a54+a03);
  a03=(a56?a03:0);
  a42=(!a56);
  a02=(a02?a54:0);
  a02=(a42?a02:0);
  a03=(a03+a02);
  a02=(a03+a63);
  if (res[0]!=0) res[0][2]=a02;
  a24=(a24*a37);
  a24=(-a24);
  a24=(a57?a24:0);
  a24=(a56?a24:0);
  a24=(a00?a24:0);
  a40=(a40*a03);
  a24=(a24+a40);
  a35=(a35+a24);
  a24=(a35+a63);
  if (res[1]!=0) res[1][0]=a24;
  a23=(a23/a26);
  a06=(a06/a26);
  a06=(a06*a37);
  a06=(-a06);
  a06=(a57?a06:0);
  a06=(a56?a06:0);
  a06=(a00?a06:0);
  a21=(a21/a26);
  a21=(a21*a03);
  a06=(a06+a21);
  a23=(a23+a06);
  a06=(a23+a63);
  if (res[1]!=0) res[1][1]=a06;
  a59=(a59*a37);
  a59=(-a59);
  a59=(a57?a59:0);
  a59=(a56?a59:0);
  a59=(a00?a59:0);
  a25=(a25*a03);
  a59=(a59-a25);
  a53=(a53+a59);
  a59=(a53+a63);
  if (res[1]!=0) res[1][2]=a59;
  a30=(a30*a37);
  a30=(-a30);
  a30=(a57?a30:0);
  a30=(a56?a30:0);
  a30=(a00?a30:0);
  a49=(a49*a03);
  a30=(a30+a49);
  a31=(a31+a30);
  a30=(a31+a63);
  if (res[1]!=0) res[1][3]=a30;
  a30=arg[5]? arg[5][0] : 0;
  a49=arg[5]? arg[5][3] : 0;
  a49=(a49*a37);
  a49=(-a49);
  a49=(a57?a49:0);
  a49=(a56?a49:0);
  a49=(a00?a49:0);
  a30=(a30+a49);
  a49=(a30+a63);
  if (res[2]!=0) res[2][0]=a49;
  a49=arg[5]? arg[5][1] : 0;
  a59=arg[5]? arg[5][4] : 0;
  a59=(a59*a37);
  a59=(-a59);
  a59=(a57?a59:0);
  a59=(a56?a59:0);
  a59=(a00?a59:0);
  a49=(a49+a59);
  a59=(a49+a63);
  if (res[2]!=0) res[2][1]=a59;
  a59=arg[5]? arg[5][2] : 0;
  a25=arg[5]? arg[5][5] : 0;
  a25=(a25*a37);
  a25=(-a25);
  a57=(a57?a25:0);
  a56=(a56?a57:0);
  a00=(a00?a56:0);
  a59=(a59+a00);
  a63=(a59+a63);
  if (res[2]!=0) res[2][2]=a63;
  a58=(a47?a58:0);
  if (res[3]!=0) res[3][0]=a58;
  a47=(a47?a01:0);
  a01=2.;
  a55=(a55?a01:0);
  a42=(a42?a55:0);
  a32=(a32?a42:0);
  a47=(a47+a32);
  a32=(a47==a33);
  a30=(a33<a30);
  a49=(a33<a49);
  a30=(a30&&a49);
  a59=(a33<a59);
  a30=(a30&&a59);
  a59=-1.0000000000000001e-09;
  a49=(a59<=a23);
  a23=(a05*a23);
  a23=(a51+a23);
  a42=1.0000000000000001e-09;
  a23=(a23+a42);
  a23=(a33<=a23);
  a55=(a59<=a03);
  a01=(a59<=a53);
  a05=(a05*a53);
  a51=(a51+a05);
  a51=(a51+a42);
  a03=(a03<=a51);
  a33=(a33<a35);
  a59=(a59<=a31);
  a59=(!a59);
  a31=8.;
  a59=(a59?a31:0);
  a59=(a33?a59:0);
  a33=(!a33);
  a31=7.;
  a33=(a33?a31:0);
  a59=(a59+a33);
  a59=(a03?a59:0);
  a03=(!a03);
  a33=6.;
  a03=(a03?a33:0);
  a59=(a59+a03);
  a59=(a01?a59:0);
  a01=(!a01);
  a03=5.;
  a01=(a01?a03:0);
  a59=(a59+a01);
  a59=(a55?a59:0);
  a55=(!a55);
  a01=4.;
  a55=(a55?a01:0);
  a59=(a59+a55);
  a59=(a23?a59:0);
  a23=(!a23);
  a23=(a23?a33:0);
  a59=(a59+a23);
  a59=(a49?a59:0);
  a49=(!a49);
  a49=(a49?a03:0);
  a59=(a59+a49);
  a59=(a30?a59:0);
  a30=(!a30);
  a49=3.;
  a30=(a30?a49:0);
  a59=(a59+a30);
  a59=(a32?a59:0);
  a32=(!a32);
  a32=(a32?a47:0);
  a59=(a59+a32);
  a36=(a36?a59:0);
  a62=(a62?a04:0);
  a36=(a36+a62);
  if (res[4]!=0) res[4][0]=a36;
  if (res[5]!=0) res[5][0]=a60;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f72(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_rear_only_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_rear_only_A_bogie_forward:(c[20x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f73(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f73(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_rear_only_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_rear_only_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_rear_only_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_rear_only_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_rear_only_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_rear_only_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_rear_only_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_rear_only_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_rear_only_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s57;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_rear_only_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 67;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 67*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_rear_only_A_bogie_forward:(c[20x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f74(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f72(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f74(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_rear_only_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_rear_only_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_rear_only_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_rear_only_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_rear_only_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_rear_only_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_rear_only_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_rear_only_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_rear_only_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s58;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_rear_only_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 67;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 67*sizeof(casadi_real);
  return 0;
}

/* min_preload_rear_only_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[20]) */
static int casadi_f75(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=sin(a02);
  a04=arg[0]? arg[0][1] : 0;
  a03=(a03*a04);
  a03=(-a03);
  a05=cos(a02);
  a05=(a04*a05);
  a05=(a01-a05);
  a03=atan2(a03,a05);
  a05=cos(a03);
  a05=(a01*a05);
  if (res[0]!=0) res[0][1]=a05;
  a06=(a02-a03);
  a07=cos(a06);
  a08=(a07*a04);
  if (res[0]!=0) res[0][2]=a08;
  a09=arg[0]? arg[0][2] : 0;
  a10=arg[0]? arg[0][6] : 0;
  a11=sin(a10);
  a12=arg[0]? arg[0][3] : 0;
  a13=(a11*a12);
  a14=cos(a10);
  a14=(a12*a14);
  a14=(a09-a14);
  a13=atan2(a13,a14);
  a15=(a03-a02);
  a15=sin(a15);
  a15=(a04*a15);
  a14=casadi_sq(a14);
  a11=casadi_sq(a11);
  a16=casadi_sq(a12);
  a11=(a11*a16);
  a14=(a14+a11);
  a14=sqrt(a14);
  a15=(a15/a14);
  a14=asin(a15);
  a13=(a13-a14);
  a14=-3.1415926535897931e+00;
  a13=(a13+a14);
  a11=(-a13);
  a11=sin(a11);
  a11=(a09*a11);
  a11=(a00+a11);
  a16=(a13+a10);
  a17=(-a16);
  a17=sin(a17);
  a17=(a12*a17);
  a11=(a11-a17);
  if (res[0]!=0) res[0][3]=a11;
  a13=cos(a13);
  a13=(a09*a13);
  a16=cos(a16);
  a16=(a12*a16);
  a11=(a13-a16);
  if (res[0]!=0) res[0][4]=a11;
  a03=(-a03);
  a03=sin(a03);
  a03=(a01*a03);
  if (res[0]!=0) res[0][5]=a03;
  if (res[0]!=0) res[0][6]=a07;
  a07=1.;
  a03=arg[5]? arg[5][0] : 0;
  a17=0.;
  a18=(a03==a17);
  a18=(a07&&a18);
  if (res[0]!=0) res[0][7]=a18;
  a18=arg[1]? arg[1][0] : 0;
  a19=3.;
  a20=arg[1]? arg[1][1] : 0;
  a19=(a19*a20);
  a19=(a18+a19);
  if (res[0]!=0) res[0][8]=a19;
  a05=(a05*a20);
  a08=(a08*a20);
  a05=(a05+a08);
  a08=(a11*a05);
  if (res[0]!=0) res[0][9]=a08;
  a08=arg[1]? arg[1][2] : 0;
  a08=(a18*a08);
  a18=(a16*a18);
  a08=(a08-a18);
  a18=(a11*a20);
  a18=(a08+a18);
  if (res[0]!=0) res[0][10]=a18;
  a20=(a11*a20);
  a08=(a08+a20);
  if (res[0]!=0) res[0][11]=a08;
  if (res[0]!=0) res[0][12]=a13;
  if (res[0]!=0) res[0][13]=a16;
  a06=sin(a06);
  a06=(a04*a06);
  a00=(a00+a06);
  a11=(a11*a00);
  if (res[0]!=0) res[0][14]=a11;
  a03=(a03==a17);
  if (res[0]!=0) res[0][15]=a03;
  if (res[0]!=0) res[0][16]=a00;
  if (res[0]!=0) res[0][17]=a05;
  a15=casadi_fabs(a15);
  a15=(a15<=a07);
  a15=(!a15);
  a05=2.;
  a15=(a15?a05:0);
  if (res[0]!=0) res[0][18]=a15;
  a15=256.;
  a05=arg[2]? arg[2][0] : 0;
  a05=(a05==a17);
  a17=(a05?a07:0);
  a05=(!a05);
  a14=(a10+a14);
  a00=sin(a02);
  a00=(a00*a04);
  a00=(-a00);
  a03=cos(a02);
  a03=(a04*a03);
  a01=(a01-a03);
  a00=atan2(a00,a01);
  a02=(a00-a02);
  a02=sin(a02);
  a04=(a04*a02);
  a02=cos(a10);
  a02=(a12*a02);
  a09=(a09-a02);
  a02=casadi_sq(a09);
  a10=sin(a10);
  a01=casadi_sq(a10);
  a03=casadi_sq(a12);
  a01=(a01*a03);
  a02=(a02+a01);
  a02=sqrt(a02);
  a04=(a04/a02);
  a04=asin(a04);
  a10=(a10*a12);
  a10=atan2(a10,a09);
  a04=(a04-a10);
  a14=(a14-a04);
  a14=(a14-a00);
  a14=casadi_fabs(a14);
  a00=casadi_inf;
  a14=(a14<a00);
  a14=(a14?a07:0);
  a05=(a05?a14:0);
  a17=(a17+a05);
  a07=(a07-a17);
  a15=(a15*a07);
  if (res[0]!=0) res[0][19]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f75(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_A_bogie_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_rear_only_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_middle_only_A_bogie_forward:(c[20],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f76(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55;
  a00=arg[0]? arg[0][17] : 0;
  a01=1.;
  a02=arg[0]? arg[0][9] : 0;
  a03=1.0000000000000000e-14;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a08=arg[0]? arg[0][1] : 0;
  a05=(a04-a05);
  a09=(a05/a04);
  a10=casadi_sq(a09);
  a11=arg[0]? arg[0][0] : 0;
  a12=(a10*a11);
  a13=(a08*a12);
  a13=(a07?a13:0);
  a13=(a07?a13:0);
  a06=(a06?a01:0);
  a14=casadi_sq(a05);
  a15=arg[0]? arg[0][2] : 0;
  a14=(a14/a15);
  a14=(a01-a14);
  a14=sqrt(a14);
  a14=(a07?a14:0);
  a06=(a06+a14);
  a14=casadi_sq(a06);
  a15=(a14*a11);
  a16=(a08*a15);
  a13=(a13+a16);
  a16=(a15*a05);
  a16=(a07?a16:0);
  a13=(a13+a16);
  a16=(a09*a10);
  a16=(a04*a16);
  a17=(a16*a11);
  a17=(a07?a17:0);
  a17=(a07?a17:0);
  a17=(a07?a17:0);
  a13=(a13+a17);
  a17=arg[0]? arg[0][3] : 0;
  a18=(a10*a17);
  a19=(a18*a08);
  a19=(-a19);
  a19=(a07?a19:0);
  a19=(a07?a19:0);
  a13=(a13+a19);
  a19=(a14*a17);
  a20=(a19*a08);
  a13=(a13-a20);
  a20=(a19*a05);
  a20=(-a20);
  a20=(a07?a20:0);
  a13=(a13+a20);
  a16=(a17*a16);
  a16=(-a16);
  a16=(a07?a16:0);
  a16=(a07?a16:0);
  a16=(a07?a16:0);
  a13=(a13+a16);
  a16=(a07?a12:0);
  a16=(a07?a16:0);
  a16=(a16+a15);
  a20=(-a18);
  a20=(a07?a20:0);
  a20=(a07?a20:0);
  a16=(a16+a20);
  a16=(a16-a19);
  a20=arg[0]? arg[0][4] : 0;
  a20=(a16*a20);
  a20=(a13-a20);
  a21=arg[0]? arg[0][5] : 0;
  a22=(a09*a21);
  a23=arg[0]? arg[0][6] : 0;
  a24=(a06*a04);
  a25=(a23+a24);
  a26=(a09*a25);
  a26=(a07?a26:0);
  a05=(a07?a05:0);
  a05=(a08+a05);
  a27=(a06*a05);
  a26=(a26-a27);
  a26=(a22*a26);
  a26=(-a26);
  a26=(a07?a26:0);
  a27=(a06*a21);
  a05=(a09*a05);
  a05=(a07?a05:0);
  a28=arg[0]? arg[0][7] : 0;
  a29=(a06*a28);
  a05=(a05-a29);
  a25=(a06*a25);
  a05=(a05+a25);
  a05=(a27*a05);
  a26=(a26-a05);
  a05=arg[0]? arg[0][8] : 0;
  a25=(a05*a10);
  a25=(a25*a21);
  a30=arg[1]? arg[1][1] : 0;
  a25=(a25*a30);
  a25=(a07?a25:0);
  a25=(a07?a25:0);
  a26=(a26+a25);
  a25=(a20/a26);
  a31=arg[8]? arg[8][0] : 0;
  a32=(a25*a31);
  a33=-1.;
  a32=(a32+a33);
  a34=casadi_fabs(a32);
  a03=(a03<a34);
  a02=(a02&&a03);
  a34=0.;
  a05=(a09*a05);
  a35=arg[0]? arg[0][10] : 0;
  a05=(a05*a35);
  a05=(a05*a21);
  a05=(a05*a30);
  a30=arg[0]? arg[0][11] : 0;
  a36=(a09*a30);
  a37=(a09*a28);
  a38=arg[0]? arg[0][12] : 0;
  a38=(a37*a38);
  a36=(a36+a38);
  a05=(a05-a36);
  a05=(a07?a05:0);
  a36=(a05/a26);
  a38=arg[9]? arg[9][0] : 0;
  a39=(a36*a38);
  a40=(a35*a29);
  a40=(a40*a21);
  a30=(a06*a30);
  a21=arg[0]? arg[0][13] : 0;
  a41=(a29*a21);
  a30=(a30+a41);
  a40=(a40-a30);
  a30=(a40/a26);
  a39=(a39-a30);
  a41=arg[0]? arg[0][14] : 0;
  a42=(a09*a41);
  a42=(a07?a42:0);
  a43=(a09*a08);
  a44=(a43*a11);
  a44=(a07?a44:0);
  a45=(a06*a23);
  a46=(a45*a17);
  a44=(a44-a46);
  a46=(a12*a04);
  a46=(a07?a46:0);
  a46=(a07?a46:0);
  a44=(a44+a46);
  a46=(a15*a04);
  a44=(a44+a46);
  a46=(a29*a11);
  a44=(a44-a46);
  a45=(a45*a11);
  a44=(a44+a45);
  a45=(a18*a04);
  a45=(-a45);
  a45=(a07?a45:0);
  a45=(a07?a45:0);
  a44=(a44+a45);
  a45=(a19*a04);
  a44=(a44-a45);
  a43=(a43*a17);
  a43=(-a43);
  a43=(a07?a43:0);
  a44=(a44+a43);
  a43=(a29*a17);
  a44=(a44+a43);
  a42=(a42-a44);
  a43=(a42/a26);
  a45=(a43*a38);
  a46=(a37*a17);
  a09=(a09*a23);
  a47=(a09*a11);
  a46=(a46+a47);
  a46=(a07?a46:0);
  a08=(a06*a08);
  a47=(a08*a11);
  a46=(a46-a47);
  a47=(a37*a11);
  a47=(-a47);
  a47=(a07?a47:0);
  a46=(a46+a47);
  a09=(a17*a09);
  a09=(-a09);
  a09=(a07?a09:0);
  a46=(a46+a09);
  a08=(a17*a08);
  a46=(a46+a08);
  a41=(a06*a41);
  a41=(a46+a41);
  a08=(a41/a26);
  a45=(a45-a08);
  a09=arg[4]? arg[4][0] : 0;
  a47=(a10*a23);
  a48=(a07?a47:0);
  a48=(a07?a48:0);
  a49=(a14*a23);
  a48=(a48+a49);
  a06=(a06*a14);
  a04=(a04*a06);
  a48=(a48+a04);
  a06=(a10*a24);
  a50=(a07?a06:0);
  a50=(a07?a50:0);
  a48=(a48+a50);
  a50=(a21*a48);
  a51=arg[0]? arg[0][15] : 0;
  a51=(a51*a16);
  a50=(a50+a51);
  a51=(a12*a23);
  a52=(a18*a24);
  a51=(a51-a52);
  a51=(a07?a51:0);
  a51=(a07?a51:0);
  a15=(a15*a23);
  a51=(a51+a15);
  a17=(a04*a17);
  a51=(a51-a17);
  a18=(a18*a23);
  a18=(-a18);
  a18=(a07?a18:0);
  a18=(a07?a18:0);
  a51=(a51+a18);
  a19=(a19*a23);
  a51=(a51-a19);
  a12=(a12*a24);
  a12=(a07?a12:0);
  a12=(a07?a12:0);
  a51=(a51+a12);
  a11=(a04*a11);
  a51=(a51+a11);
  a35=(a35*a51);
  a50=(a50-a35);
  a35=(a50/a26);
  a51=(a35*a31);
  a51=(a09+a51);
  a51=(a51/a32);
  a11=(a45*a51);
  a11=(-a11);
  a11=(a03?a11:0);
  a39=(a39+a11);
  a11=(a34<=a39);
  a11=(a11&&a01);
  a02=(a02&&a11);
  a11=(!a02);
  a12=(a01&&a11);
  a24=9.9999999999999998e-13;
  a22=(a37-a22);
  a22=(-a22);
  a22=(a07?a22:0);
  a19=(a22/a26);
  a23=(a19*a38);
  a27=(a27-a29);
  a18=(a27/a26);
  a23=(a23-a18);
  a17=casadi_fabs(a23);
  a17=casadi_fmax(a01,a17);
  a15=casadi_fabs(a45);
  a52=arg[0]? arg[0][16] : 0;
  a37=(a37*a52);
  a37=(a07?a37:0);
  a37=(a37-a44);
  a44=(a37/a26);
  a44=(a44*a38);
  a29=(a29*a52);
  a46=(a46+a29);
  a29=(a46/a26);
  a44=(a44-a29);
  a44=casadi_fabs(a44);
  a15=casadi_fmax(a15,a44);
  a17=casadi_fmax(a17,a15);
  a24=(a24*a17);
  a16=(a48-a16);
  a17=(a16/a26);
  a15=(a17*a31);
  a15=(a15/a32);
  a45=(a45*a15);
  a45=(-a45);
  a45=(a03?a45:0);
  a23=(a23+a45);
  a45=casadi_fabs(a23);
  a24=(a24<a45);
  a24=(a03&&a24);
  a12=(a12&&a24);
  a12=(a12&&a01);
  a45=(a34<a23);
  a45=(!a45);
  a45=(a12&&a45);
  a32=(!a45);
  a12=(a12&&a32);
  a39=(a39/a23);
  a44=(-a39);
  a44=(a24?a44:0);
  a44=(a12?a44:0);
  a29=(a44<a34);
  a00=(a00&&a29);
  a00=(!a00);
  a44=(a00?a44:0);
  a29=arg[0]? arg[0][18] : 0;
  a38=128.;
  a53=(a26!=a34);
  a54=casadi_fabs(a26);
  a55=casadi_inf;
  a54=(a54<a55);
  a46=casadi_fabs(a46);
  a46=(a46<a55);
  a06=(-a06);
  a06=(a07?a06:0);
  a06=(a07?a06:0);
  a06=(a06-a04);
  a47=(-a47);
  a47=(a07?a47:0);
  a47=(a07?a47:0);
  a06=(a06+a47);
  a06=(a06-a49);
  a10=(a10*a28);
  a10=(a07?a10:0);
  a07=(a07?a10:0);
  a06=(a06+a07);
  a14=(a14*a28);
  a06=(a06+a14);
  a14=(a06*a52);
  a14=casadi_fabs(a14);
  a14=(a14<a55);
  a48=(a48*a52);
  a13=(a13-a48);
  a13=casadi_fabs(a13);
  a13=(a13<a55);
  a37=casadi_fabs(a37);
  a37=(a37<a55);
  a41=casadi_fabs(a41);
  a41=(a41<a55);
  a20=casadi_fabs(a20);
  a20=(a20<a55);
  a42=casadi_fabs(a42);
  a42=(a42<a55);
  a27=casadi_fabs(a27);
  a27=(a27<a55);
  a48=casadi_fabs(a06);
  a48=(a48<a55);
  a16=casadi_fabs(a16);
  a16=(a16<a55);
  a22=casadi_fabs(a22);
  a22=(a22<a55);
  a40=casadi_fabs(a40);
  a40=(a40<a55);
  a21=(a21*a06);
  a52=casadi_fabs(a21);
  a52=(a52<a55);
  a50=casadi_fabs(a50);
  a50=(a50<a55);
  a05=casadi_fabs(a05);
  a05=(a05<a55);
  a05=(a05?a01:0);
  a50=(a50?a05:0);
  a52=(a52?a50:0);
  a40=(a40?a52:0);
  a22=(a22?a40:0);
  a16=(a16?a22:0);
  a48=(a48?a16:0);
  a27=(a27?a48:0);
  a42=(a42?a27:0);
  a20=(a20?a42:0);
  a41=(a41?a20:0);
  a37=(a37?a41:0);
  a13=(a13?a37:0);
  a14=(a14?a13:0);
  a46=(a46?a14:0);
  a54=(a54?a46:0);
  a53=(a53?a54:0);
  a53=(a01-a53);
  a38=(a38*a53);
  a29=(a29+a38);
  a38=arg[0]? arg[0][19] : 0;
  a29=(a29+a38);
  a38=(a29==a34);
  a53=(!a38);
  a54=casadi_nan;
  a54=(a53?a54:0);
  a44=(a44+a54);
  if (res[0]!=0) res[0][0]=a44;
  a51=(-a51);
  a51=(a03?a51:0);
  a15=(a15*a39);
  a03=(a03?a15:0);
  a03=(a24?a03:0);
  a03=(a51+a03);
  a03=(a12?a03:0);
  a15=(!a12);
  a02=(a02?a51:0);
  a02=(a15?a02:0);
  a03=(a03+a02);
  a02=(a03+a54);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a54;
  a19=(a19*a39);
  a19=(-a19);
  a19=(a24?a19:0);
  a19=(a12?a19:0);
  a19=(a00?a19:0);
  a43=(a43*a03);
  a19=(a19+a43);
  a36=(a36+a19);
  a19=(a36+a54);
  if (res[1]!=0) res[1][0]=a19;
  a17=(a17*a39);
  a17=(-a17);
  a17=(a24?a17:0);
  a17=(a12?a17:0);
  a17=(a00?a17:0);
  a25=(a25*a03);
  a17=(a17+a25);
  a35=(a35+a17);
  a17=(a35+a54);
  if (res[1]!=0) res[1][1]=a17;
  a21=(a21/a26);
  a06=(a06/a26);
  a06=(a06*a39);
  a06=(-a06);
  a06=(a24?a06:0);
  a06=(a12?a06:0);
  a06=(a00?a06:0);
  a21=(a21+a06);
  a06=(a21+a54);
  if (res[1]!=0) res[1][2]=a06;
  a18=(a18*a39);
  a18=(-a18);
  a18=(a24?a18:0);
  a18=(a12?a18:0);
  a18=(a00?a18:0);
  a08=(a08*a03);
  a18=(a18+a08);
  a30=(a30+a18);
  a18=(a30+a54);
  if (res[1]!=0) res[1][3]=a18;
  a18=arg[5]? arg[5][0] : 0;
  a08=arg[5]? arg[5][3] : 0;
  a08=(a08*a39);
  a08=(-a08);
  a08=(a24?a08:0);
  a08=(a12?a08:0);
  a08=(a00?a08:0);
  a18=(a18+a08);
  a08=(a18+a54);
  if (res[2]!=0) res[2][0]=a08;
  a08=arg[5]? arg[5][1] : 0;
  a06=arg[5]? arg[5][4] : 0;
  a06=(a06*a39);
  a06=(-a06);
  a06=(a24?a06:0);
  a06=(a12?a06:0);
  a06=(a00?a06:0);
  a08=(a08+a06);
  a06=(a08+a54);
  if (res[2]!=0) res[2][1]=a06;
  a06=arg[5]? arg[5][2] : 0;
  a26=arg[5]? arg[5][5] : 0;
  a26=(a26*a39);
  a26=(-a26);
  a24=(a24?a26:0);
  a12=(a12?a24:0);
  a00=(a00?a12:0);
  a06=(a06+a00);
  a54=(a06+a54);
  if (res[2]!=0) res[2][2]=a54;
  a23=(a45?a23:0);
  if (res[3]!=0) res[3][0]=a23;
  a45=(a45?a01:0);
  a01=2.;
  a11=(a11?a01:0);
  a15=(a15?a11:0);
  a32=(a32?a15:0);
  a45=(a45+a32);
  a32=(a45==a34);
  a18=(a34<a18);
  a08=(a34<a08);
  a18=(a18&&a08);
  a06=(a34<a06);
  a18=(a18&&a06);
  a06=-1.0000000000000001e-09;
  a08=(a06<=a03);
  a15=(a06<=a35);
  a35=(a31*a35);
  a35=(a09+a35);
  a11=1.0000000000000001e-09;
  a35=(a35+a11);
  a03=(a03<=a35);
  a35=(a06<=a21);
  a31=(a31*a21);
  a09=(a09+a31);
  a09=(a09+a11);
  a09=(a34<=a09);
  a34=(a34<a36);
  a06=(a06<=a30);
  a06=(!a06);
  a30=8.;
  a06=(a06?a30:0);
  a06=(a34?a06:0);
  a34=(!a34);
  a30=7.;
  a34=(a34?a30:0);
  a06=(a06+a34);
  a06=(a09?a06:0);
  a09=(!a09);
  a34=6.;
  a09=(a09?a34:0);
  a06=(a06+a09);
  a06=(a35?a06:0);
  a35=(!a35);
  a09=5.;
  a35=(a35?a09:0);
  a06=(a06+a35);
  a06=(a03?a06:0);
  a03=(!a03);
  a03=(a03?a34:0);
  a06=(a06+a03);
  a06=(a15?a06:0);
  a15=(!a15);
  a15=(a15?a09:0);
  a06=(a06+a15);
  a06=(a08?a06:0);
  a08=(!a08);
  a15=4.;
  a08=(a08?a15:0);
  a06=(a06+a08);
  a06=(a18?a06:0);
  a18=(!a18);
  a08=3.;
  a18=(a18?a08:0);
  a06=(a06+a18);
  a06=(a32?a06:0);
  a32=(!a32);
  a32=(a32?a45:0);
  a06=(a06+a32);
  a38=(a38?a06:0);
  a53=(a53?a33:0);
  a38=(a38+a53);
  if (res[4]!=0) res[4][0]=a38;
  if (res[5]!=0) res[5][0]=a29;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f76(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_middle_only_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_middle_only_A_bogie_forward:(c[20x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f77(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f77(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_middle_only_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_middle_only_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_middle_only_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_middle_only_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_middle_only_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_middle_only_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_middle_only_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_middle_only_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_middle_only_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s57;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_middle_only_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 56;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 56*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_middle_only_A_bogie_forward:(c[20x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f78(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f76(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f78(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_middle_only_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_middle_only_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_middle_only_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_middle_only_A_bogie_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_middle_only_A_bogie_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_middle_only_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_middle_only_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_middle_only_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_middle_only_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s58;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_middle_only_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 56;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 56*sizeof(casadi_real);
  return 0;
}

/* min_preload_middle_only_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[20]) */
static int casadi_f79(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a00-a05);
  a04=atan2(a04,a05);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a09=arg[0]? arg[0][0] : 0;
  a10=cos(a07);
  a10=(a06*a10);
  a10=(a09-a10);
  a08=atan2(a08,a10);
  a10=(a08-a07);
  a10=sin(a10);
  a10=(a06*a10);
  a05=casadi_sq(a05);
  a02=casadi_sq(a02);
  a11=casadi_sq(a03);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=sqrt(a05);
  a10=(a10/a05);
  a05=asin(a10);
  a04=(a04-a05);
  a05=-3.1415926535897931e+00;
  a04=(a04+a05);
  a02=cos(a04);
  a02=(a00*a02);
  if (res[0]!=0) res[0][0]=a02;
  a11=(-a08);
  a11=sin(a11);
  a11=(a09*a11);
  if (res[0]!=0) res[0][1]=a11;
  a11=arg[0]? arg[0][4] : 0;
  a12=casadi_sq(a11);
  if (res[0]!=0) res[0][2]=a12;
  a12=(a04+a01);
  a13=cos(a12);
  a13=(a03*a13);
  if (res[0]!=0) res[0][3]=a13;
  a14=(a07-a08);
  a15=sin(a14);
  a15=(a06*a15);
  a15=(a11+a15);
  if (res[0]!=0) res[0][4]=a15;
  a02=(a02-a13);
  if (res[0]!=0) res[0][5]=a02;
  a08=cos(a08);
  a08=(a09*a08);
  if (res[0]!=0) res[0][6]=a08;
  a14=cos(a14);
  a16=(a14*a06);
  if (res[0]!=0) res[0][7]=a16;
  if (res[0]!=0) res[0][8]=a14;
  a14=1.;
  a17=arg[5]? arg[5][0] : 0;
  a18=0.;
  a19=(a17==a18);
  a19=(a14&&a19);
  if (res[0]!=0) res[0][9]=a19;
  a19=arg[1]? arg[1][0] : 0;
  a20=3.;
  a21=arg[1]? arg[1][1] : 0;
  a20=(a20*a21);
  a20=(a19+a20);
  if (res[0]!=0) res[0][10]=a20;
  a08=(a08*a21);
  a16=(a16*a21);
  a08=(a08+a16);
  a16=(a02*a08);
  if (res[0]!=0) res[0][11]=a16;
  a16=arg[1]? arg[1][2] : 0;
  a16=(a19*a16);
  a13=(a13*a19);
  a16=(a16-a13);
  a13=(a02*a21);
  a13=(a16+a13);
  if (res[0]!=0) res[0][12]=a13;
  a21=(a02*a21);
  a16=(a16+a21);
  if (res[0]!=0) res[0][13]=a16;
  a02=(a02*a15);
  if (res[0]!=0) res[0][14]=a02;
  if (res[0]!=0) res[0][15]=a08;
  a04=(-a04);
  a04=sin(a04);
  a04=(a00*a04);
  a11=(a11+a04);
  a12=(-a12);
  a12=sin(a12);
  a12=(a03*a12);
  a11=(a11-a12);
  if (res[0]!=0) res[0][16]=a11;
  a17=(a17==a18);
  if (res[0]!=0) res[0][17]=a17;
  a10=casadi_fabs(a10);
  a10=(a10<=a14);
  a10=(!a10);
  a17=2.;
  a10=(a10?a17:0);
  if (res[0]!=0) res[0][18]=a10;
  a10=256.;
  a17=arg[2]? arg[2][0] : 0;
  a17=(a17==a18);
  a18=(a17?a14:0);
  a17=(!a17);
  a05=(a01+a05);
  a11=sin(a07);
  a11=(a11*a06);
  a11=(-a11);
  a12=cos(a07);
  a12=(a06*a12);
  a09=(a09-a12);
  a11=atan2(a11,a09);
  a07=(a11-a07);
  a07=sin(a07);
  a06=(a06*a07);
  a07=cos(a01);
  a07=(a03*a07);
  a00=(a00-a07);
  a07=casadi_sq(a00);
  a01=sin(a01);
  a09=casadi_sq(a01);
  a12=casadi_sq(a03);
  a09=(a09*a12);
  a07=(a07+a09);
  a07=sqrt(a07);
  a06=(a06/a07);
  a06=asin(a06);
  a01=(a01*a03);
  a01=atan2(a01,a00);
  a06=(a06-a01);
  a05=(a05-a06);
  a05=(a05-a11);
  a05=casadi_fabs(a05);
  a11=casadi_inf;
  a05=(a05<a11);
  a05=(a05?a14:0);
  a17=(a17?a05:0);
  a18=(a18+a17);
  a14=(a14-a18);
  a10=(a10*a14);
  if (res[0]!=0) res[0][19]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f79(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_A_bogie_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_middle_only_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_zero_A_bogie_forward:(c[20],geom[7],loads[3],spring[2],cohesion,flat[6],H,friction,face_friction)->(x[3],q[4],flat_loads[3],ok) */
static int casadi_f80(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141;
  a000=0.;
  if (res[0]!=0) res[0][0]=a000;
  a001=arg[1]? arg[1][4] : 0;
  a002=arg[6]? arg[6][0] : 0;
  a003=(a001<=a002);
  a004=(!a003);
  a002=(a001-a002);
  a005=(a002/a001);
  a006=arg[0]? arg[0][0] : 0;
  a007=(a005*a006);
  a007=(a004?a007:0);
  a008=arg[0]? arg[0][1] : 0;
  a009=(a005*a008);
  a010=arg[0]? arg[0][2] : 0;
  a011=(a009*a010);
  a011=(a004?a011:0);
  a012=1.;
  a003=(a003?a012:0);
  a013=casadi_sq(a002);
  a014=arg[0]? arg[0][3] : 0;
  a013=(a013/a014);
  a013=(a012-a013);
  a013=sqrt(a013);
  a013=(a004?a013:0);
  a003=(a003+a013);
  a013=arg[0]? arg[0][4] : 0;
  a014=(a003*a013);
  a015=arg[0]? arg[0][5] : 0;
  a016=(a014*a015);
  a011=(a011-a016);
  a016=casadi_sq(a005);
  a017=(a016*a010);
  a018=(a017*a001);
  a018=(a004?a018:0);
  a018=(a004?a018:0);
  a011=(a011+a018);
  a018=casadi_sq(a003);
  a019=(a018*a010);
  a020=(a019*a001);
  a011=(a011+a020);
  a020=arg[0]? arg[0][6] : 0;
  a021=(a003*a020);
  a022=(a021*a010);
  a011=(a011-a022);
  a014=(a014*a010);
  a011=(a011+a014);
  a014=(a016*a015);
  a022=(a014*a001);
  a022=(-a022);
  a022=(a004?a022:0);
  a022=(a004?a022:0);
  a011=(a011+a022);
  a022=(a018*a015);
  a023=(a022*a001);
  a011=(a011-a023);
  a009=(a009*a015);
  a009=(-a009);
  a009=(a004?a009:0);
  a011=(a011+a009);
  a009=(a021*a015);
  a011=(a011+a009);
  a007=(a007-a011);
  a009=arg[0]? arg[0][7] : 0;
  a023=(a005*a009);
  a024=(a003*a001);
  a025=(a013+a024);
  a026=(a005*a025);
  a026=(a004?a026:0);
  a027=(a004?a002:0);
  a027=(a008+a027);
  a028=(a003*a027);
  a026=(a026-a028);
  a026=(a023*a026);
  a026=(-a026);
  a026=(a004?a026:0);
  a028=(a003*a009);
  a027=(a005*a027);
  a027=(a004?a027:0);
  a027=(a027-a021);
  a025=(a003*a025);
  a027=(a027+a025);
  a027=(a028*a027);
  a026=(a026-a027);
  a027=arg[0]? arg[0][8] : 0;
  a025=(a027*a016);
  a025=(a025*a009);
  a029=arg[1]? arg[1][1] : 0;
  a025=(a025*a029);
  a025=(a004?a025:0);
  a025=(a004?a025:0);
  a026=(a026+a025);
  a025=(a007/a026);
  a030=arg[8]? arg[8][0] : 0;
  a031=(a025*a030);
  a032=(a005*a020);
  a033=(a032*a015);
  a034=(a005*a013);
  a035=(a034*a010);
  a033=(a033+a035);
  a033=(a004?a033:0);
  a035=(a003*a008);
  a036=(a035*a010);
  a033=(a033-a036);
  a036=(a032*a010);
  a036=(-a036);
  a036=(a004?a036:0);
  a033=(a033+a036);
  a034=(a015*a034);
  a034=(-a034);
  a034=(a004?a034:0);
  a033=(a033+a034);
  a035=(a015*a035);
  a033=(a033+a035);
  a006=(a003*a006);
  a006=(a033+a006);
  a035=(a006/a026);
  a031=(a031-a035);
  a034=(a008*a017);
  a034=(a004?a034:0);
  a034=(a004?a034:0);
  a036=(a008*a019);
  a034=(a034+a036);
  a036=(a019*a002);
  a036=(a004?a036:0);
  a034=(a034+a036);
  a036=(a005*a016);
  a036=(a001*a036);
  a037=(a036*a010);
  a037=(a004?a037:0);
  a037=(a004?a037:0);
  a037=(a004?a037:0);
  a034=(a034+a037);
  a037=(a014*a008);
  a037=(-a037);
  a037=(a004?a037:0);
  a037=(a004?a037:0);
  a034=(a034+a037);
  a008=(a022*a008);
  a034=(a034-a008);
  a002=(a022*a002);
  a002=(-a002);
  a002=(a004?a002:0);
  a034=(a034+a002);
  a036=(a015*a036);
  a036=(-a036);
  a036=(a004?a036:0);
  a036=(a004?a036:0);
  a036=(a004?a036:0);
  a034=(a034+a036);
  a036=(a016*a013);
  a002=(a004?a036:0);
  a002=(a004?a002:0);
  a008=(a018*a013);
  a002=(a002+a008);
  a037=(a003*a018);
  a001=(a001*a037);
  a002=(a002+a001);
  a037=(a016*a024);
  a038=(a004?a037:0);
  a038=(a004?a038:0);
  a002=(a002+a038);
  a038=arg[0]? arg[0][9] : 0;
  a039=(a002*a038);
  a039=(a034-a039);
  a040=(a039/a026);
  a041=arg[7]? arg[7][0] : 0;
  a042=(a040*a041);
  a043=(a031*a042);
  a044=(a032*a038);
  a044=(a004?a044:0);
  a044=(a044-a011);
  a011=(a044/a026);
  a045=(a011*a030);
  a046=(a021*a038);
  a033=(a033+a046);
  a046=(a033/a026);
  a045=(a045-a046);
  a047=(a004?a017:0);
  a047=(a004?a047:0);
  a047=(a047+a019);
  a048=(-a014);
  a048=(a004?a048:0);
  a048=(a004?a048:0);
  a047=(a047+a048);
  a047=(a047-a022);
  a048=arg[0]? arg[0][10] : 0;
  a048=(a047*a048);
  a034=(a034-a048);
  a048=(a034/a026);
  a049=(a048*a041);
  a050=-1.;
  a049=(a049+a050);
  a051=(a045*a049);
  a043=(a043-a051);
  a051=casadi_fabs(a043);
  a052=casadi_inf;
  a053=(a051<a052);
  a054=1.0000000000000000e-14;
  a055=casadi_fabs(a031);
  a056=casadi_fabs(a045);
  a057=casadi_fmax(a055,a056);
  a057=casadi_fmax(a000,a057);
  a058=casadi_fabs(a049);
  a059=casadi_fabs(a042);
  a060=casadi_fmax(a058,a059);
  a057=casadi_fmax(a057,a060);
  a057=casadi_fmax(a057,a012);
  a060=casadi_fabs(a048);
  a061=casadi_fabs(a040);
  a062=casadi_fmax(a060,a061);
  a057=casadi_fmax(a057,a062);
  a037=(-a037);
  a037=(a004?a037:0);
  a037=(a004?a037:0);
  a037=(a037-a001);
  a036=(-a036);
  a036=(a004?a036:0);
  a036=(a004?a036:0);
  a037=(a037+a036);
  a037=(a037-a008);
  a016=(a016*a020);
  a016=(a004?a016:0);
  a016=(a004?a016:0);
  a037=(a037+a016);
  a018=(a018*a020);
  a037=(a037+a018);
  a038=(a037*a038);
  a018=(a038/a026);
  a020=(a041*a018);
  a050=(a050-a020);
  a020=casadi_fabs(a050);
  a016=casadi_fmax(a000,a020);
  a057=casadi_fmax(a057,a016);
  a057=casadi_fmax(a057,a012);
  a016=casadi_fabs(a018);
  a008=casadi_fmax(a000,a016);
  a057=casadi_fmax(a057,a008);
  a008=casadi_fabs(a025);
  a036=casadi_fabs(a011);
  a062=casadi_fmax(a008,a036);
  a057=casadi_fmax(a057,a062);
  a057=casadi_fmax(a012,a057);
  a057=casadi_sq(a057);
  a054=(a054*a057);
  a051=(a054<a051);
  a053=(a053&&a051);
  a051=-1.0000000000000001e-09;
  a027=(a005*a027);
  a057=arg[0]? arg[0][11] : 0;
  a027=(a027*a057);
  a027=(a027*a009);
  a027=(a027*a029);
  a029=arg[0]? arg[0][12] : 0;
  a005=(a005*a029);
  a062=arg[0]? arg[0][13] : 0;
  a062=(a032*a062);
  a005=(a005+a062);
  a027=(a027-a005);
  a027=(a004?a027:0);
  a005=(a027/a026);
  a030=(a005*a030);
  a062=(a057*a021);
  a062=(a062*a009);
  a003=(a003*a029);
  a029=arg[0]? arg[0][14] : 0;
  a009=(a021*a029);
  a003=(a003+a009);
  a062=(a062-a003);
  a003=(a062/a026);
  a030=(a030-a003);
  a009=arg[4]? arg[4][0] : 0;
  a063=(a029*a002);
  a064=arg[0]? arg[0][15] : 0;
  a064=(a064*a047);
  a063=(a063+a064);
  a064=(a017*a013);
  a065=(a014*a024);
  a064=(a064-a065);
  a064=(a004?a064:0);
  a064=(a004?a064:0);
  a019=(a019*a013);
  a064=(a064+a019);
  a015=(a001*a015);
  a064=(a064-a015);
  a014=(a014*a013);
  a014=(-a014);
  a014=(a004?a014:0);
  a014=(a004?a014:0);
  a064=(a064+a014);
  a022=(a022*a013);
  a064=(a064-a022);
  a017=(a017*a024);
  a017=(a004?a017:0);
  a017=(a004?a017:0);
  a064=(a064+a017);
  a001=(a001*a010);
  a064=(a064+a001);
  a057=(a057*a064);
  a063=(a063-a057);
  a057=(a063/a026);
  a064=(a057*a041);
  a064=(a009+a064);
  a001=(a045*a064);
  a010=(a030*a042);
  a001=(a001-a010);
  a043=(a053?a043:0);
  a010=(!a053);
  a010=(a010?a012:0);
  a043=(a043+a010);
  a001=(a001/a043);
  a010=(a001*a031);
  a010=(a030+a010);
  a017=(a030*a049);
  a024=(a031*a064);
  a017=(a017-a024);
  a017=(a017/a043);
  a043=(a017*a045);
  a010=(a010+a043);
  a010=(a051<=a010);
  a053=(a053&&a010);
  a010=(a001*a049);
  a010=(a064+a010);
  a043=(a017*a042);
  a010=(a010+a043);
  a010=(a051<=a010);
  a053=(a053&&a010);
  a010=(a051<=a001);
  a053=(a053&&a010);
  a010=(a001*a048);
  a010=(a057+a010);
  a043=(a017*a040);
  a010=(a010+a043);
  a010=(a051<=a010);
  a053=(a053&&a010);
  a029=(a029*a037);
  a010=(a029/a026);
  a043=(a010*a041);
  a043=(a009+a043);
  a024=(a017*a050);
  a024=(a043+a024);
  a024=(a051<=a024);
  a053=(a053&&a024);
  a024=(a051<=a017);
  a053=(a053&&a024);
  a024=(a017*a018);
  a024=(a010-a024);
  a024=(a051<=a024);
  a053=(a053&&a024);
  a024=(a001*a025);
  a024=(a005+a024);
  a022=(a017*a011);
  a024=(a024+a022);
  a024=(a051<=a024);
  a053=(a053&&a024);
  a001=(a053?a001:0);
  a024=(!a053);
  a022=(a056<a052);
  a056=(a054<a056);
  a022=(a022&&a056);
  a056=(-a045);
  a056=(a022?a056:0);
  a013=(!a022);
  a013=(a013?a012:0);
  a056=(a056+a013);
  a056=(a030/a056);
  a013=(a056*a045);
  a013=(a030+a013);
  a013=(a051<=a013);
  a022=(a022&&a013);
  a013=(a056*a042);
  a013=(a064+a013);
  a013=(a051<=a013);
  a022=(a022&&a013);
  a022=(a022&&a012);
  a013=(a056*a040);
  a013=(a057+a013);
  a013=(a051<=a013);
  a022=(a022&&a013);
  a013=(a056*a050);
  a013=(a043+a013);
  a013=(a051<=a013);
  a022=(a022&&a013);
  a013=(a051<=a056);
  a022=(a022&&a013);
  a013=(a056*a018);
  a013=(a010-a013);
  a013=(a051<=a013);
  a022=(a022&&a013);
  a013=(a056*a011);
  a013=(a005+a013);
  a013=(a051<=a013);
  a022=(a022&&a013);
  a013=(!a022);
  a014=(a031*a040);
  a015=(a045*a048);
  a014=(a014-a015);
  a015=casadi_fabs(a014);
  a019=(a015<a052);
  a015=(a054<a015);
  a019=(a019&&a015);
  a015=(a045*a057);
  a065=(a030*a040);
  a015=(a015-a065);
  a014=(a019?a014:0);
  a065=(!a019);
  a065=(a065?a012:0);
  a014=(a014+a065);
  a015=(a015/a014);
  a065=(a015*a031);
  a065=(a030+a065);
  a066=(a030*a048);
  a067=(a031*a057);
  a066=(a066-a067);
  a066=(a066/a014);
  a014=(a066*a045);
  a065=(a065+a014);
  a065=(a051<=a065);
  a019=(a019&&a065);
  a065=(a015*a049);
  a065=(a064+a065);
  a014=(a066*a042);
  a065=(a065+a014);
  a065=(a051<=a065);
  a019=(a019&&a065);
  a065=(a051<=a015);
  a019=(a019&&a065);
  a065=(a015*a048);
  a065=(a057+a065);
  a014=(a066*a040);
  a065=(a065+a014);
  a065=(a051<=a065);
  a019=(a019&&a065);
  a065=(a066*a050);
  a065=(a043+a065);
  a065=(a051<=a065);
  a019=(a019&&a065);
  a065=(a051<=a066);
  a019=(a019&&a065);
  a065=(a066*a018);
  a065=(a010-a065);
  a065=(a051<=a065);
  a019=(a019&&a065);
  a065=(a015*a025);
  a065=(a005+a065);
  a014=(a066*a011);
  a065=(a065+a014);
  a065=(a051<=a065);
  a019=(a019&&a065);
  a015=(a019?a015:0);
  a065=(!a019);
  a014=(a031*a050);
  a067=casadi_fabs(a014);
  a068=(a067<a052);
  a067=(a054<a067);
  a068=(a068&&a067);
  a067=(a045*a043);
  a069=(a030*a050);
  a067=(a067-a069);
  a014=(a068?a014:0);
  a069=(!a068);
  a069=(a069?a012:0);
  a014=(a014+a069);
  a067=(a067/a014);
  a069=(a067*a031);
  a069=(a030+a069);
  a070=(a031*a043);
  a070=(a070/a014);
  a014=(a070*a045);
  a069=(a069-a014);
  a069=(a051<=a069);
  a068=(a068&&a069);
  a069=(a067*a049);
  a069=(a064+a069);
  a014=(a070*a042);
  a069=(a069-a014);
  a069=(a051<=a069);
  a068=(a068&&a069);
  a069=(a051<=a067);
  a068=(a068&&a069);
  a069=(a067*a048);
  a069=(a057+a069);
  a014=(a070*a040);
  a069=(a069-a014);
  a069=(a051<=a069);
  a068=(a068&&a069);
  a069=(a070*a050);
  a069=(a043-a069);
  a069=(a051<=a069);
  a068=(a068&&a069);
  a069=(-a070);
  a014=(a051<=a069);
  a068=(a068&&a014);
  a014=(a070*a018);
  a014=(a010+a014);
  a014=(a051<=a014);
  a068=(a068&&a014);
  a014=(a067*a025);
  a014=(a005+a014);
  a070=(a070*a011);
  a014=(a014-a070);
  a014=(a051<=a014);
  a068=(a068&&a014);
  a067=(a068?a067:0);
  a014=(!a068);
  a070=(a055<a052);
  a055=(a054<a055);
  a070=(a070&&a055);
  a055=(a070?a031:0);
  a071=(!a070);
  a071=(a071?a012:0);
  a055=(a055+a071);
  a055=(a030/a055);
  a071=(a055*a031);
  a071=(a030-a071);
  a071=(a051<=a071);
  a070=(a070&&a071);
  a071=(a055*a049);
  a071=(a064-a071);
  a071=(a051<=a071);
  a070=(a070&&a071);
  a071=(-a055);
  a072=(a051<=a071);
  a070=(a070&&a072);
  a072=(a055*a048);
  a072=(a057-a072);
  a072=(a051<=a072);
  a070=(a070&&a072);
  a072=(a051<=a043);
  a070=(a070&&a072);
  a070=(a070&&a012);
  a073=(a051<=a010);
  a070=(a070&&a073);
  a055=(a055*a025);
  a055=(a005-a055);
  a055=(a051<=a055);
  a070=(a070&&a055);
  a071=(a070?a071:0);
  a055=(!a070);
  a074=(a031*a018);
  a075=casadi_fabs(a074);
  a076=(a075<a052);
  a075=(a054<a075);
  a076=(a076&&a075);
  a075=(a045*a010);
  a077=(a030*a018);
  a075=(a075+a077);
  a074=(-a074);
  a074=(a076?a074:0);
  a077=(!a076);
  a077=(a077?a012:0);
  a074=(a074+a077);
  a075=(a075/a074);
  a077=(a075*a031);
  a077=(a030+a077);
  a078=(a031*a010);
  a078=(a078/a074);
  a074=(a078*a045);
  a077=(a077-a074);
  a077=(a051<=a077);
  a076=(a076&&a077);
  a077=(a075*a049);
  a077=(a064+a077);
  a074=(a078*a042);
  a077=(a077-a074);
  a077=(a051<=a077);
  a076=(a076&&a077);
  a077=(a051<=a075);
  a076=(a076&&a077);
  a077=(a075*a048);
  a077=(a057+a077);
  a074=(a078*a040);
  a077=(a077-a074);
  a077=(a051<=a077);
  a076=(a076&&a077);
  a077=(a078*a050);
  a077=(a043-a077);
  a077=(a051<=a077);
  a076=(a076&&a077);
  a077=(-a078);
  a074=(a051<=a077);
  a076=(a076&&a074);
  a074=(a078*a018);
  a074=(a010+a074);
  a074=(a051<=a074);
  a076=(a076&&a074);
  a074=(a075*a025);
  a074=(a005+a074);
  a078=(a078*a011);
  a074=(a074-a078);
  a074=(a051<=a074);
  a076=(a076&&a074);
  a075=(a076?a075:0);
  a074=(!a076);
  a078=(a031*a011);
  a079=(a045*a025);
  a078=(a078-a079);
  a079=casadi_fabs(a078);
  a080=(a079<a052);
  a079=(a054<a079);
  a080=(a080&&a079);
  a079=(a045*a005);
  a081=(a030*a011);
  a079=(a079-a081);
  a078=(a080?a078:0);
  a081=(!a080);
  a081=(a081?a012:0);
  a078=(a078+a081);
  a079=(a079/a078);
  a081=(a079*a031);
  a081=(a030+a081);
  a082=(a030*a025);
  a083=(a031*a005);
  a082=(a082-a083);
  a082=(a082/a078);
  a078=(a082*a045);
  a081=(a081+a078);
  a081=(a051<=a081);
  a080=(a080&&a081);
  a081=(a079*a049);
  a081=(a064+a081);
  a078=(a082*a042);
  a081=(a081+a078);
  a081=(a051<=a081);
  a080=(a080&&a081);
  a081=(a051<=a079);
  a080=(a080&&a081);
  a081=(a079*a048);
  a081=(a057+a081);
  a078=(a082*a040);
  a081=(a081+a078);
  a081=(a051<=a081);
  a080=(a080&&a081);
  a081=(a082*a050);
  a081=(a043+a081);
  a081=(a051<=a081);
  a080=(a080&&a081);
  a081=(a051<=a082);
  a080=(a080&&a081);
  a081=(a082*a018);
  a081=(a010-a081);
  a081=(a051<=a081);
  a080=(a080&&a081);
  a081=(a079*a025);
  a081=(a005+a081);
  a078=(a082*a011);
  a081=(a081+a078);
  a081=(a051<=a081);
  a080=(a080&&a081);
  a079=(a080?a079:0);
  a081=(!a080);
  a078=(a059<a052);
  a059=(a054<a059);
  a078=(a078&&a059);
  a059=(-a042);
  a059=(a078?a059:0);
  a083=(!a078);
  a083=(a083?a012:0);
  a059=(a059+a083);
  a059=(a064/a059);
  a083=(a059*a045);
  a083=(a030+a083);
  a083=(a051<=a083);
  a078=(a078&&a083);
  a083=(a059*a042);
  a083=(a064+a083);
  a083=(a051<=a083);
  a078=(a078&&a083);
  a078=(a078&&a012);
  a083=(a059*a040);
  a083=(a057+a083);
  a083=(a051<=a083);
  a078=(a078&&a083);
  a083=(a059*a050);
  a083=(a043+a083);
  a083=(a051<=a083);
  a078=(a078&&a083);
  a083=(a051<=a059);
  a078=(a078&&a083);
  a083=(a059*a018);
  a083=(a010-a083);
  a083=(a051<=a083);
  a078=(a078&&a083);
  a083=(a059*a011);
  a083=(a005+a083);
  a083=(a051<=a083);
  a078=(a078&&a083);
  a083=(!a078);
  a084=(a049*a040);
  a085=(a042*a048);
  a084=(a084-a085);
  a085=casadi_fabs(a084);
  a086=(a085<a052);
  a085=(a054<a085);
  a086=(a086&&a085);
  a085=(a042*a057);
  a087=(a064*a040);
  a085=(a085-a087);
  a084=(a086?a084:0);
  a087=(!a086);
  a087=(a087?a012:0);
  a084=(a084+a087);
  a085=(a085/a084);
  a087=(a085*a031);
  a087=(a030+a087);
  a088=(a064*a048);
  a089=(a049*a057);
  a088=(a088-a089);
  a088=(a088/a084);
  a084=(a088*a045);
  a087=(a087+a084);
  a087=(a051<=a087);
  a086=(a086&&a087);
  a087=(a085*a049);
  a087=(a064+a087);
  a084=(a088*a042);
  a087=(a087+a084);
  a087=(a051<=a087);
  a086=(a086&&a087);
  a087=(a051<=a085);
  a086=(a086&&a087);
  a087=(a085*a048);
  a087=(a057+a087);
  a084=(a088*a040);
  a087=(a087+a084);
  a087=(a051<=a087);
  a086=(a086&&a087);
  a087=(a088*a050);
  a087=(a043+a087);
  a087=(a051<=a087);
  a086=(a086&&a087);
  a087=(a051<=a088);
  a086=(a086&&a087);
  a087=(a088*a018);
  a087=(a010-a087);
  a087=(a051<=a087);
  a086=(a086&&a087);
  a087=(a085*a025);
  a087=(a005+a087);
  a084=(a088*a011);
  a087=(a087+a084);
  a087=(a051<=a087);
  a086=(a086&&a087);
  a085=(a086?a085:0);
  a087=(!a086);
  a084=(a049*a050);
  a089=casadi_fabs(a084);
  a090=(a089<a052);
  a089=(a054<a089);
  a090=(a090&&a089);
  a089=(a042*a043);
  a091=(a064*a050);
  a089=(a089-a091);
  a084=(a090?a084:0);
  a091=(!a090);
  a091=(a091?a012:0);
  a084=(a084+a091);
  a089=(a089/a084);
  a091=(a089*a031);
  a091=(a030+a091);
  a092=(a049*a043);
  a092=(a092/a084);
  a084=(a092*a045);
  a091=(a091-a084);
  a091=(a051<=a091);
  a090=(a090&&a091);
  a091=(a089*a049);
  a091=(a064+a091);
  a084=(a092*a042);
  a091=(a091-a084);
  a091=(a051<=a091);
  a090=(a090&&a091);
  a091=(a051<=a089);
  a090=(a090&&a091);
  a091=(a089*a048);
  a091=(a057+a091);
  a084=(a092*a040);
  a091=(a091-a084);
  a091=(a051<=a091);
  a090=(a090&&a091);
  a091=(a092*a050);
  a091=(a043-a091);
  a091=(a051<=a091);
  a090=(a090&&a091);
  a091=(-a092);
  a084=(a051<=a091);
  a090=(a090&&a084);
  a084=(a092*a018);
  a084=(a010+a084);
  a084=(a051<=a084);
  a090=(a090&&a084);
  a084=(a089*a025);
  a084=(a005+a084);
  a092=(a092*a011);
  a084=(a084-a092);
  a084=(a051<=a084);
  a090=(a090&&a084);
  a089=(a090?a089:0);
  a084=(!a090);
  a092=(a058<a052);
  a058=(a054<a058);
  a092=(a092&&a058);
  a058=(a092?a049:0);
  a093=(!a092);
  a093=(a093?a012:0);
  a058=(a058+a093);
  a058=(a064/a058);
  a093=(a058*a031);
  a093=(a030-a093);
  a093=(a051<=a093);
  a092=(a092&&a093);
  a093=(a058*a049);
  a093=(a064-a093);
  a093=(a051<=a093);
  a092=(a092&&a093);
  a093=(-a058);
  a094=(a051<=a093);
  a092=(a092&&a094);
  a094=(a058*a048);
  a094=(a057-a094);
  a094=(a051<=a094);
  a092=(a092&&a094);
  a092=(a092&&a072);
  a092=(a092&&a012);
  a092=(a092&&a073);
  a058=(a058*a025);
  a058=(a005-a058);
  a058=(a051<=a058);
  a092=(a092&&a058);
  a093=(a092?a093:0);
  a058=(!a092);
  a094=(a049*a018);
  a095=casadi_fabs(a094);
  a096=(a095<a052);
  a095=(a054<a095);
  a096=(a096&&a095);
  a095=(a042*a010);
  a097=(a064*a018);
  a095=(a095+a097);
  a094=(-a094);
  a094=(a096?a094:0);
  a097=(!a096);
  a097=(a097?a012:0);
  a094=(a094+a097);
  a095=(a095/a094);
  a097=(a095*a031);
  a097=(a030+a097);
  a098=(a049*a010);
  a098=(a098/a094);
  a094=(a098*a045);
  a097=(a097-a094);
  a097=(a051<=a097);
  a096=(a096&&a097);
  a097=(a095*a049);
  a097=(a064+a097);
  a094=(a098*a042);
  a097=(a097-a094);
  a097=(a051<=a097);
  a096=(a096&&a097);
  a097=(a051<=a095);
  a096=(a096&&a097);
  a097=(a095*a048);
  a097=(a057+a097);
  a094=(a098*a040);
  a097=(a097-a094);
  a097=(a051<=a097);
  a096=(a096&&a097);
  a097=(a098*a050);
  a097=(a043-a097);
  a097=(a051<=a097);
  a096=(a096&&a097);
  a097=(-a098);
  a094=(a051<=a097);
  a096=(a096&&a094);
  a094=(a098*a018);
  a094=(a010+a094);
  a094=(a051<=a094);
  a096=(a096&&a094);
  a094=(a095*a025);
  a094=(a005+a094);
  a098=(a098*a011);
  a094=(a094-a098);
  a094=(a051<=a094);
  a096=(a096&&a094);
  a095=(a096?a095:0);
  a094=(!a096);
  a098=(a049*a011);
  a099=(a042*a025);
  a098=(a098-a099);
  a099=casadi_fabs(a098);
  a100=(a099<a052);
  a099=(a054<a099);
  a100=(a100&&a099);
  a099=(a042*a005);
  a101=(a064*a011);
  a099=(a099-a101);
  a098=(a100?a098:0);
  a101=(!a100);
  a101=(a101?a012:0);
  a098=(a098+a101);
  a099=(a099/a098);
  a101=(a099*a031);
  a101=(a030+a101);
  a102=(a064*a025);
  a103=(a049*a005);
  a102=(a102-a103);
  a102=(a102/a098);
  a098=(a102*a045);
  a101=(a101+a098);
  a101=(a051<=a101);
  a100=(a100&&a101);
  a101=(a099*a049);
  a101=(a064+a101);
  a098=(a102*a042);
  a101=(a101+a098);
  a101=(a051<=a101);
  a100=(a100&&a101);
  a101=(a051<=a099);
  a100=(a100&&a101);
  a101=(a099*a048);
  a101=(a057+a101);
  a098=(a102*a040);
  a101=(a101+a098);
  a101=(a051<=a101);
  a100=(a100&&a101);
  a101=(a102*a050);
  a101=(a043+a101);
  a101=(a051<=a101);
  a100=(a100&&a101);
  a101=(a051<=a102);
  a100=(a100&&a101);
  a101=(a102*a018);
  a101=(a010-a101);
  a101=(a051<=a101);
  a100=(a100&&a101);
  a101=(a099*a025);
  a101=(a005+a101);
  a098=(a102*a011);
  a101=(a101+a098);
  a101=(a051<=a101);
  a100=(a100&&a101);
  a099=(a100?a099:0);
  a101=(!a100);
  a098=(a061<a052);
  a061=(a054<a061);
  a098=(a098&&a061);
  a061=(a098?a040:0);
  a103=(!a098);
  a103=(a103?a012:0);
  a061=(a061+a103);
  a061=(a057/a061);
  a103=(a061*a045);
  a103=(a030-a103);
  a103=(a051<=a103);
  a098=(a098&&a103);
  a103=(a061*a042);
  a103=(a064-a103);
  a103=(a051<=a103);
  a098=(a098&&a103);
  a098=(a098&&a012);
  a103=(a061*a040);
  a103=(a057-a103);
  a103=(a051<=a103);
  a098=(a098&&a103);
  a103=(a061*a050);
  a103=(a043-a103);
  a103=(a051<=a103);
  a098=(a098&&a103);
  a103=(-a061);
  a104=(a051<=a103);
  a098=(a098&&a104);
  a104=(a061*a018);
  a104=(a010+a104);
  a104=(a051<=a104);
  a098=(a098&&a104);
  a061=(a061*a011);
  a061=(a005-a061);
  a061=(a051<=a061);
  a098=(a098&&a061);
  a061=(!a098);
  a104=(a020<a052);
  a020=(a054<a020);
  a104=(a104&&a020);
  a020=(a104?a050:0);
  a105=(!a104);
  a105=(a105?a012:0);
  a020=(a020+a105);
  a020=(a043/a020);
  a105=(a020*a045);
  a105=(a030-a105);
  a105=(a051<=a105);
  a104=(a104&&a105);
  a105=(a020*a042);
  a105=(a064-a105);
  a105=(a051<=a105);
  a104=(a104&&a105);
  a104=(a104&&a012);
  a105=(a020*a040);
  a105=(a057-a105);
  a105=(a051<=a105);
  a104=(a104&&a105);
  a105=(a020*a050);
  a105=(a043-a105);
  a105=(a051<=a105);
  a104=(a104&&a105);
  a105=(-a020);
  a106=(a051<=a105);
  a104=(a104&&a106);
  a106=(a020*a018);
  a106=(a010+a106);
  a106=(a051<=a106);
  a104=(a104&&a106);
  a020=(a020*a011);
  a020=(a005-a020);
  a020=(a051<=a020);
  a104=(a104&&a020);
  a020=(!a104);
  a106=(a054<a012);
  a106=(a012&&a106);
  a107=(a051<=a030);
  a106=(a106&&a107);
  a107=(a051<=a064);
  a106=(a106&&a107);
  a106=(a106&&a012);
  a107=(a051<=a057);
  a106=(a106&&a107);
  a106=(a106&&a072);
  a106=(a106&&a012);
  a106=(a106&&a073);
  a107=(a051<=a005);
  a106=(a106&&a107);
  a107=(!a106);
  a108=(a016<a052);
  a016=(a054<a016);
  a108=(a108&&a016);
  a016=(-a018);
  a016=(a108?a016:0);
  a109=(!a108);
  a109=(a109?a012:0);
  a016=(a016+a109);
  a016=(a010/a016);
  a109=(a016*a045);
  a109=(a030-a109);
  a109=(a051<=a109);
  a108=(a108&&a109);
  a109=(a016*a042);
  a109=(a064-a109);
  a109=(a051<=a109);
  a108=(a108&&a109);
  a108=(a108&&a012);
  a109=(a016*a040);
  a109=(a057-a109);
  a109=(a051<=a109);
  a108=(a108&&a109);
  a109=(a016*a050);
  a109=(a043-a109);
  a109=(a051<=a109);
  a108=(a108&&a109);
  a109=(-a016);
  a110=(a051<=a109);
  a108=(a108&&a110);
  a110=(a016*a018);
  a110=(a010+a110);
  a110=(a051<=a110);
  a108=(a108&&a110);
  a016=(a016*a011);
  a016=(a005-a016);
  a016=(a051<=a016);
  a108=(a108&&a016);
  a016=(!a108);
  a110=(a036<a052);
  a036=(a054<a036);
  a110=(a110&&a036);
  a036=(a110?a011:0);
  a111=(!a110);
  a111=(a111?a012:0);
  a036=(a036+a111);
  a036=(a005/a036);
  a111=(a036*a045);
  a111=(a030-a111);
  a111=(a051<=a111);
  a110=(a110&&a111);
  a111=(a036*a042);
  a111=(a064-a111);
  a111=(a051<=a111);
  a110=(a110&&a111);
  a110=(a110&&a012);
  a111=(a036*a040);
  a111=(a057-a111);
  a111=(a051<=a111);
  a110=(a110&&a111);
  a111=(a036*a050);
  a111=(a043-a111);
  a111=(a051<=a111);
  a110=(a110&&a111);
  a111=(-a036);
  a112=(a051<=a111);
  a110=(a110&&a112);
  a112=(a036*a018);
  a112=(a010+a112);
  a112=(a051<=a112);
  a110=(a110&&a112);
  a036=(a036*a011);
  a036=(a005-a036);
  a036=(a051<=a036);
  a110=(a110&&a036);
  a036=(!a110);
  a112=(a048*a050);
  a113=casadi_fabs(a112);
  a114=(a113<a052);
  a113=(a054<a113);
  a114=(a114&&a113);
  a113=(a040*a043);
  a115=(a057*a050);
  a113=(a113-a115);
  a112=(a114?a112:0);
  a115=(!a114);
  a115=(a115?a012:0);
  a112=(a112+a115);
  a113=(a113/a112);
  a115=(a113*a031);
  a115=(a030+a115);
  a116=(a048*a043);
  a116=(a116/a112);
  a112=(a116*a045);
  a115=(a115-a112);
  a115=(a051<=a115);
  a114=(a114&&a115);
  a115=(a113*a049);
  a115=(a064+a115);
  a112=(a116*a042);
  a115=(a115-a112);
  a115=(a051<=a115);
  a114=(a114&&a115);
  a115=(a051<=a113);
  a114=(a114&&a115);
  a115=(a113*a048);
  a115=(a057+a115);
  a112=(a116*a040);
  a115=(a115-a112);
  a115=(a051<=a115);
  a114=(a114&&a115);
  a115=(a116*a050);
  a115=(a043-a115);
  a115=(a051<=a115);
  a114=(a114&&a115);
  a115=(-a116);
  a112=(a051<=a115);
  a114=(a114&&a112);
  a112=(a116*a018);
  a112=(a010+a112);
  a112=(a051<=a112);
  a114=(a114&&a112);
  a112=(a113*a025);
  a112=(a005+a112);
  a116=(a116*a011);
  a112=(a112-a116);
  a112=(a051<=a112);
  a114=(a114&&a112);
  a113=(a114?a113:0);
  a112=(!a114);
  a116=(a060<a052);
  a060=(a054<a060);
  a116=(a116&&a060);
  a060=(a116?a048:0);
  a117=(!a116);
  a117=(a117?a012:0);
  a060=(a060+a117);
  a060=(a057/a060);
  a117=(a060*a031);
  a117=(a030-a117);
  a117=(a051<=a117);
  a116=(a116&&a117);
  a117=(a060*a049);
  a117=(a064-a117);
  a117=(a051<=a117);
  a116=(a116&&a117);
  a117=(-a060);
  a118=(a051<=a117);
  a116=(a116&&a118);
  a118=(a060*a048);
  a118=(a057-a118);
  a118=(a051<=a118);
  a116=(a116&&a118);
  a116=(a116&&a072);
  a116=(a116&&a012);
  a116=(a116&&a073);
  a060=(a060*a025);
  a060=(a005-a060);
  a060=(a051<=a060);
  a116=(a116&&a060);
  a117=(a116?a117:0);
  a060=(!a116);
  a118=(a048*a018);
  a119=casadi_fabs(a118);
  a120=(a119<a052);
  a119=(a054<a119);
  a120=(a120&&a119);
  a119=(a040*a010);
  a121=(a057*a018);
  a119=(a119+a121);
  a118=(-a118);
  a118=(a120?a118:0);
  a121=(!a120);
  a121=(a121?a012:0);
  a118=(a118+a121);
  a119=(a119/a118);
  a121=(a119*a031);
  a121=(a030+a121);
  a122=(a048*a010);
  a122=(a122/a118);
  a118=(a122*a045);
  a121=(a121-a118);
  a121=(a051<=a121);
  a120=(a120&&a121);
  a121=(a119*a049);
  a121=(a064+a121);
  a118=(a122*a042);
  a121=(a121-a118);
  a121=(a051<=a121);
  a120=(a120&&a121);
  a121=(a051<=a119);
  a120=(a120&&a121);
  a121=(a119*a048);
  a121=(a057+a121);
  a118=(a122*a040);
  a121=(a121-a118);
  a121=(a051<=a121);
  a120=(a120&&a121);
  a121=(a122*a050);
  a121=(a043-a121);
  a121=(a051<=a121);
  a120=(a120&&a121);
  a121=(-a122);
  a118=(a051<=a121);
  a120=(a120&&a118);
  a118=(a122*a018);
  a118=(a010+a118);
  a118=(a051<=a118);
  a120=(a120&&a118);
  a118=(a119*a025);
  a118=(a005+a118);
  a122=(a122*a011);
  a118=(a118-a122);
  a118=(a051<=a118);
  a120=(a120&&a118);
  a119=(a120?a119:0);
  a118=(!a120);
  a122=(a048*a011);
  a123=(a040*a025);
  a122=(a122-a123);
  a123=casadi_fabs(a122);
  a124=(a123<a052);
  a123=(a054<a123);
  a124=(a124&&a123);
  a123=(a040*a005);
  a125=(a057*a011);
  a123=(a123-a125);
  a122=(a124?a122:0);
  a125=(!a124);
  a125=(a125?a012:0);
  a122=(a122+a125);
  a123=(a123/a122);
  a125=(a123*a031);
  a125=(a030+a125);
  a126=(a057*a025);
  a127=(a048*a005);
  a126=(a126-a127);
  a126=(a126/a122);
  a122=(a126*a045);
  a125=(a125+a122);
  a125=(a051<=a125);
  a124=(a124&&a125);
  a125=(a123*a049);
  a125=(a064+a125);
  a122=(a126*a042);
  a125=(a125+a122);
  a125=(a051<=a125);
  a124=(a124&&a125);
  a125=(a051<=a123);
  a124=(a124&&a125);
  a125=(a123*a048);
  a125=(a057+a125);
  a122=(a126*a040);
  a125=(a125+a122);
  a125=(a051<=a125);
  a124=(a124&&a125);
  a125=(a126*a050);
  a125=(a043+a125);
  a125=(a051<=a125);
  a124=(a124&&a125);
  a125=(a051<=a126);
  a124=(a124&&a125);
  a125=(a126*a018);
  a125=(a010-a125);
  a125=(a051<=a125);
  a124=(a124&&a125);
  a125=(a123*a025);
  a125=(a005+a125);
  a122=(a126*a011);
  a125=(a125+a122);
  a125=(a051<=a125);
  a124=(a124&&a125);
  a123=(a124?a123:0);
  a125=(!a124);
  a122=(a054<a000);
  a122=(a012&&a122);
  a127=(!a122);
  a127=(a127?a012:0);
  a128=(a043/a127);
  a129=(a128*a031);
  a129=(a030-a129);
  a129=(a051<=a129);
  a129=(a122&&a129);
  a130=(a128*a049);
  a130=(a064-a130);
  a130=(a051<=a130);
  a129=(a129&&a130);
  a130=(-a128);
  a131=(a051<=a130);
  a129=(a129&&a131);
  a131=(a128*a048);
  a131=(a057-a131);
  a131=(a051<=a131);
  a129=(a129&&a131);
  a129=(a129&&a072);
  a129=(a129&&a012);
  a129=(a129&&a073);
  a128=(a128*a025);
  a128=(a005-a128);
  a128=(a051<=a128);
  a129=(a129&&a128);
  a130=(a129?a130:0);
  a128=(!a129);
  a131=(a050*a010);
  a132=(a043*a018);
  a131=(a131+a132);
  a131=(a131/a127);
  a132=(a131*a031);
  a132=(a030+a132);
  a132=(a051<=a132);
  a132=(a122&&a132);
  a133=(a131*a049);
  a133=(a064+a133);
  a133=(a051<=a133);
  a132=(a132&&a133);
  a133=(a051<=a131);
  a132=(a132&&a133);
  a133=(a131*a048);
  a133=(a057+a133);
  a133=(a051<=a133);
  a132=(a132&&a133);
  a132=(a132&&a072);
  a132=(a132&&a012);
  a132=(a132&&a073);
  a133=(a131*a025);
  a133=(a005+a133);
  a133=(a051<=a133);
  a132=(a132&&a133);
  a131=(a132?a131:0);
  a133=(!a132);
  a134=(a050*a025);
  a135=casadi_fabs(a134);
  a136=(a135<a052);
  a135=(a054<a135);
  a136=(a136&&a135);
  a135=(a050*a005);
  a137=(a043*a011);
  a135=(a135-a137);
  a134=(-a134);
  a134=(a136?a134:0);
  a137=(!a136);
  a137=(a137?a012:0);
  a134=(a134+a137);
  a135=(a135/a134);
  a137=(a135*a031);
  a137=(a030+a137);
  a138=(a043*a025);
  a138=(a138/a134);
  a134=(a138*a045);
  a137=(a137+a134);
  a137=(a051<=a137);
  a136=(a136&&a137);
  a137=(a135*a049);
  a137=(a064+a137);
  a134=(a138*a042);
  a137=(a137+a134);
  a137=(a051<=a137);
  a136=(a136&&a137);
  a137=(a051<=a135);
  a136=(a136&&a137);
  a137=(a135*a048);
  a137=(a057+a137);
  a134=(a138*a040);
  a137=(a137+a134);
  a137=(a051<=a137);
  a136=(a136&&a137);
  a137=(a138*a050);
  a137=(a043+a137);
  a137=(a051<=a137);
  a136=(a136&&a137);
  a137=(a051<=a138);
  a136=(a136&&a137);
  a137=(a138*a018);
  a137=(a010-a137);
  a137=(a051<=a137);
  a136=(a136&&a137);
  a137=(a135*a025);
  a137=(a005+a137);
  a134=(a138*a011);
  a137=(a137+a134);
  a137=(a051<=a137);
  a136=(a136&&a137);
  a135=(a136?a135:0);
  a137=(!a136);
  a127=(a010/a127);
  a134=(a127*a031);
  a134=(a030+a134);
  a134=(a051<=a134);
  a122=(a122&&a134);
  a134=(a127*a049);
  a134=(a064+a134);
  a134=(a051<=a134);
  a122=(a122&&a134);
  a134=(a051<=a127);
  a122=(a122&&a134);
  a134=(a127*a048);
  a134=(a057+a134);
  a134=(a051<=a134);
  a122=(a122&&a134);
  a122=(a122&&a072);
  a122=(a122&&a012);
  a122=(a122&&a073);
  a134=(a127*a025);
  a134=(a005+a134);
  a134=(a051<=a134);
  a122=(a122&&a134);
  a127=(a122?a127:0);
  a134=(!a122);
  a139=(a008<a052);
  a008=(a054<a008);
  a139=(a139&&a008);
  a008=(-a025);
  a008=(a139?a008:0);
  a140=(!a139);
  a140=(a140?a012:0);
  a008=(a008+a140);
  a008=(a005/a008);
  a140=(a008*a031);
  a140=(a030+a140);
  a140=(a051<=a140);
  a139=(a139&&a140);
  a140=(a008*a049);
  a140=(a064+a140);
  a140=(a051<=a140);
  a139=(a139&&a140);
  a140=(a051<=a008);
  a139=(a139&&a140);
  a140=(a008*a048);
  a140=(a057+a140);
  a140=(a051<=a140);
  a139=(a139&&a140);
  a139=(a139&&a072);
  a139=(a139&&a012);
  a139=(a139&&a073);
  a073=(a008*a025);
  a073=(a005+a073);
  a073=(a051<=a073);
  a139=(a139&&a073);
  a008=(a139?a008:0);
  a073=(!a139);
  a072=(a018*a025);
  a140=casadi_fabs(a072);
  a141=(a140<a052);
  a054=(a054<a140);
  a141=(a141&&a054);
  a054=(a018*a005);
  a140=(a010*a011);
  a054=(a054+a140);
  a072=(a141?a072:0);
  a140=(!a141);
  a140=(a140?a012:0);
  a072=(a072+a140);
  a054=(a054/a072);
  a031=(a054*a031);
  a030=(a030-a031);
  a031=(a010*a025);
  a031=(a031/a072);
  a045=(a031*a045);
  a030=(a030+a045);
  a030=(a051<=a030);
  a141=(a141&&a030);
  a049=(a054*a049);
  a064=(a064-a049);
  a042=(a031*a042);
  a064=(a064+a042);
  a064=(a051<=a064);
  a141=(a141&&a064);
  a064=(-a054);
  a042=(a051<=a064);
  a141=(a141&&a042);
  a042=(a054*a048);
  a042=(a057-a042);
  a049=(a031*a040);
  a042=(a042+a049);
  a042=(a051<=a042);
  a141=(a141&&a042);
  a050=(a031*a050);
  a043=(a043+a050);
  a043=(a051<=a043);
  a141=(a141&&a043);
  a043=(a051<=a031);
  a141=(a141&&a043);
  a043=(a031*a018);
  a043=(a010-a043);
  a043=(a051<=a043);
  a141=(a141&&a043);
  a054=(a054*a025);
  a054=(a005-a054);
  a043=(a031*a011);
  a054=(a054+a043);
  a054=(a051<=a054);
  a141=(a141&&a054);
  a064=(a141?a064:0);
  a064=(a073?a064:0);
  a008=(a008+a064);
  a008=(a134?a008:0);
  a127=(a127+a008);
  a127=(a137?a127:0);
  a135=(a135+a127);
  a135=(a133?a135:0);
  a131=(a131+a135);
  a131=(a128?a131:0);
  a130=(a130+a131);
  a130=(a125?a130:0);
  a123=(a123+a130);
  a123=(a118?a123:0);
  a119=(a119+a123);
  a119=(a060?a119:0);
  a117=(a117+a119);
  a117=(a112?a117:0);
  a113=(a113+a117);
  a113=(a036?a113:0);
  a113=(a016?a113:0);
  a113=(a107?a113:0);
  a113=(a020?a113:0);
  a113=(a061?a113:0);
  a113=(a101?a113:0);
  a099=(a099+a113);
  a099=(a094?a099:0);
  a095=(a095+a099);
  a095=(a058?a095:0);
  a093=(a093+a095);
  a093=(a084?a093:0);
  a089=(a089+a093);
  a089=(a087?a089:0);
  a085=(a085+a089);
  a085=(a083?a085:0);
  a085=(a081?a085:0);
  a079=(a079+a085);
  a079=(a074?a079:0);
  a075=(a075+a079);
  a075=(a055?a075:0);
  a071=(a071+a075);
  a071=(a014?a071:0);
  a067=(a067+a071);
  a067=(a065?a067:0);
  a015=(a015+a067);
  a015=(a013?a015:0);
  a015=(a024?a015:0);
  a001=(a001+a015);
  if (res[0]!=0) res[0][1]=a001;
  a017=(a053?a017:0);
  a056=(a022?a056:0);
  a066=(a019?a066:0);
  a069=(a068?a069:0);
  a077=(a076?a077:0);
  a082=(a080?a082:0);
  a059=(a078?a059:0);
  a088=(a086?a088:0);
  a091=(a090?a091:0);
  a097=(a096?a097:0);
  a102=(a100?a102:0);
  a103=(a098?a103:0);
  a105=(a104?a105:0);
  a109=(a108?a109:0);
  a111=(a110?a111:0);
  a115=(a114?a115:0);
  a121=(a120?a121:0);
  a126=(a124?a126:0);
  a138=(a136?a138:0);
  a031=(a141?a031:0);
  a031=(a073?a031:0);
  a031=(a134?a031:0);
  a031=(a137?a031:0);
  a138=(a138+a031);
  a138=(a133?a138:0);
  a138=(a128?a138:0);
  a138=(a125?a138:0);
  a126=(a126+a138);
  a126=(a118?a126:0);
  a121=(a121+a126);
  a121=(a060?a121:0);
  a121=(a112?a121:0);
  a115=(a115+a121);
  a115=(a036?a115:0);
  a111=(a111+a115);
  a111=(a016?a111:0);
  a109=(a109+a111);
  a109=(a107?a109:0);
  a109=(a020?a109:0);
  a105=(a105+a109);
  a105=(a061?a105:0);
  a103=(a103+a105);
  a103=(a101?a103:0);
  a102=(a102+a103);
  a102=(a094?a102:0);
  a097=(a097+a102);
  a097=(a058?a097:0);
  a097=(a084?a097:0);
  a091=(a091+a097);
  a091=(a087?a091:0);
  a088=(a088+a091);
  a088=(a083?a088:0);
  a059=(a059+a088);
  a059=(a081?a059:0);
  a082=(a082+a059);
  a082=(a074?a082:0);
  a077=(a077+a082);
  a077=(a055?a077:0);
  a077=(a014?a077:0);
  a069=(a069+a077);
  a069=(a065?a069:0);
  a066=(a066+a069);
  a066=(a013?a066:0);
  a056=(a056+a066);
  a056=(a024?a056:0);
  a017=(a017+a056);
  if (res[0]!=0) res[0][2]=a017;
  a025=(a025*a001);
  a011=(a011*a017);
  a025=(a025+a011);
  a005=(a005+a025);
  if (res[1]!=0) res[1][0]=a005;
  a048=(a048*a001);
  a040=(a040*a017);
  a048=(a048+a040);
  a057=(a057+a048);
  if (res[1]!=0) res[1][1]=a057;
  a018=(a018*a017);
  a010=(a010-a018);
  if (res[1]!=0) res[1][2]=a010;
  a035=(a035*a001);
  a046=(a046*a017);
  a035=(a035+a046);
  a003=(a003+a035);
  if (res[1]!=0) res[1][3]=a003;
  a035=arg[5]? arg[5][0] : 0;
  if (res[2]!=0) res[2][0]=a035;
  a035=arg[5]? arg[5][1] : 0;
  if (res[2]!=0) res[2][1]=a035;
  a035=arg[5]? arg[5][2] : 0;
  if (res[2]!=0) res[2][2]=a035;
  a035=arg[0]? arg[0][16] : 0;
  a046=128.;
  a018=(a026!=a000);
  a026=casadi_fabs(a026);
  a026=(a026<a052);
  a033=casadi_fabs(a033);
  a033=(a033<a052);
  a038=casadi_fabs(a038);
  a038=(a038<a052);
  a039=casadi_fabs(a039);
  a039=(a039<a052);
  a044=casadi_fabs(a044);
  a044=(a044<a052);
  a006=casadi_fabs(a006);
  a006=(a006<a052);
  a034=casadi_fabs(a034);
  a034=(a034<a052);
  a007=casadi_fabs(a007);
  a007=(a007<a052);
  a028=(a028-a021);
  a028=casadi_fabs(a028);
  a028=(a028<a052);
  a037=casadi_fabs(a037);
  a037=(a037<a052);
  a002=(a002-a047);
  a002=casadi_fabs(a002);
  a002=(a002<a052);
  a032=(a032-a023);
  a032=(-a032);
  a004=(a004?a032:0);
  a004=casadi_fabs(a004);
  a004=(a004<a052);
  a062=casadi_fabs(a062);
  a062=(a062<a052);
  a029=casadi_fabs(a029);
  a029=(a029<a052);
  a063=casadi_fabs(a063);
  a063=(a063<a052);
  a027=casadi_fabs(a027);
  a027=(a027<a052);
  a027=(a027?a012:0);
  a063=(a063?a027:0);
  a029=(a029?a063:0);
  a062=(a062?a029:0);
  a004=(a004?a062:0);
  a002=(a002?a004:0);
  a037=(a037?a002:0);
  a028=(a028?a037:0);
  a007=(a007?a028:0);
  a034=(a034?a007:0);
  a006=(a006?a034:0);
  a044=(a044?a006:0);
  a039=(a039?a044:0);
  a038=(a038?a039:0);
  a033=(a033?a038:0);
  a026=(a026?a033:0);
  a018=(a018?a026:0);
  a018=(a012-a018);
  a046=(a046*a018);
  a035=(a035+a046);
  a046=arg[0]? arg[0][17] : 0;
  a035=(a035+a046);
  a035=(a035==a000);
  a053=(a053?a012:0);
  a022=(a022?a012:0);
  a019=(a019?a012:0);
  a068=(a068?a012:0);
  a070=(a070?a012:0);
  a076=(a076?a012:0);
  a080=(a080?a012:0);
  a078=(a078?a012:0);
  a086=(a086?a012:0);
  a090=(a090?a012:0);
  a092=(a092?a012:0);
  a096=(a096?a012:0);
  a100=(a100?a012:0);
  a098=(a098?a012:0);
  a104=(a104?a012:0);
  a106=(a106?a012:0);
  a108=(a108?a012:0);
  a110=(a110?a012:0);
  a114=(a114?a012:0);
  a116=(a116?a012:0);
  a120=(a120?a012:0);
  a124=(a124?a012:0);
  a129=(a129?a012:0);
  a132=(a132?a012:0);
  a136=(a136?a012:0);
  a122=(a122?a012:0);
  a139=(a139?a012:0);
  a141=(a141?a012:0);
  a073=(a073?a141:0);
  a139=(a139+a073);
  a134=(a134?a139:0);
  a122=(a122+a134);
  a137=(a137?a122:0);
  a136=(a136+a137);
  a133=(a133?a136:0);
  a132=(a132+a133);
  a128=(a128?a132:0);
  a129=(a129+a128);
  a125=(a125?a129:0);
  a124=(a124+a125);
  a118=(a118?a124:0);
  a120=(a120+a118);
  a060=(a060?a120:0);
  a116=(a116+a060);
  a112=(a112?a116:0);
  a114=(a114+a112);
  a036=(a036?a114:0);
  a110=(a110+a036);
  a016=(a016?a110:0);
  a108=(a108+a016);
  a107=(a107?a108:0);
  a106=(a106+a107);
  a020=(a020?a106:0);
  a104=(a104+a020);
  a061=(a061?a104:0);
  a098=(a098+a061);
  a101=(a101?a098:0);
  a100=(a100+a101);
  a094=(a094?a100:0);
  a096=(a096+a094);
  a058=(a058?a096:0);
  a092=(a092+a058);
  a084=(a084?a092:0);
  a090=(a090+a084);
  a087=(a087?a090:0);
  a086=(a086+a087);
  a083=(a083?a086:0);
  a078=(a078+a083);
  a081=(a081?a078:0);
  a080=(a080+a081);
  a074=(a074?a080:0);
  a076=(a076+a074);
  a055=(a055?a076:0);
  a070=(a070+a055);
  a014=(a014?a070:0);
  a068=(a068+a014);
  a065=(a065?a068:0);
  a019=(a019+a065);
  a013=(a013?a019:0);
  a022=(a022+a013);
  a024=(a024?a022:0);
  a053=(a053+a024);
  a053=(a053==a012);
  a053=(!a053);
  a012=9.;
  a053=(a053?a012:0);
  a012=(a053==a000);
  a024=arg[0]? arg[0][18] : 0;
  a022=(a051<=a001);
  a013=(a051<=a057);
  a057=(a041*a057);
  a057=(a009+a057);
  a019=1.0000000000000001e-09;
  a057=(a057+a019);
  a001=(a001<=a057);
  a057=(a051<=a017);
  a065=(a051<=a010);
  a041=(a041*a010);
  a009=(a009+a041);
  a009=(a009+a019);
  a017=(a017<=a009);
  a005=(a000<a005);
  a051=(a051<=a003);
  a051=(!a051);
  a003=8.;
  a051=(a051?a003:0);
  a051=(a005?a051:0);
  a005=(!a005);
  a003=7.;
  a005=(a005?a003:0);
  a051=(a051+a005);
  a051=(a017?a051:0);
  a017=(!a017);
  a005=6.;
  a017=(a017?a005:0);
  a051=(a051+a017);
  a051=(a065?a051:0);
  a065=(!a065);
  a017=5.;
  a065=(a065?a017:0);
  a051=(a051+a065);
  a051=(a057?a051:0);
  a057=(!a057);
  a065=4.;
  a057=(a057?a065:0);
  a051=(a051+a057);
  a051=(a001?a051:0);
  a001=(!a001);
  a001=(a001?a005:0);
  a051=(a051+a001);
  a051=(a013?a051:0);
  a013=(!a013);
  a013=(a013?a017:0);
  a051=(a051+a013);
  a051=(a022?a051:0);
  a022=(!a022);
  a022=(a022?a065:0);
  a051=(a051+a022);
  a024=(a024?a051:0);
  a051=arg[0]? arg[0][19] : 0;
  a024=(a024+a051);
  a024=(a012?a024:0);
  a012=(!a012);
  a012=(a012?a053:0);
  a024=(a024+a012);
  a024=(a024==a000);
  a035=(a035&&a024);
  if (res[3]!=0) res[3][0]=a035;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f80(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_zero_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_A_bogie_forward_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_zero_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "H";
    case 7: return "friction";
    case 8: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "ok";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_zero_A_bogie_forward:(c[20x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],ok[1x4096]) */
static int casadi_f81(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+4;
  for (i=0; i<4; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f81(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_zero_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_zero_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_zero_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_zero_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_zero_A_bogie_forward_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_zero_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_zero_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "H";
    case 7: return "friction";
    case 8: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_zero_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "ok";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_zero_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s57;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_zero_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 142;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 142*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_zero_A_bogie_forward:(c[20x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],ok[1x128]) */
static int casadi_f82(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+4;
  for (i=0; i<4; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f80(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=20;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_A_bogie_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f82(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_A_bogie_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_zero_A_bogie_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_zero_A_bogie_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_zero_A_bogie_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_zero_A_bogie_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_zero_A_bogie_forward_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_zero_A_bogie_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_zero_A_bogie_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "H";
    case 7: return "friction";
    case 8: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_zero_A_bogie_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "ok";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_zero_A_bogie_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s58;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_zero_A_bogie_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_A_bogie_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 142;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_A_bogie_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 142*sizeof(casadi_real);
  return 0;
}

/* min_preload_zero_A_bogie_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6])->(c[20]) */
static int casadi_f83(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a00-a05);
  a04=atan2(a04,a05);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a09=arg[0]? arg[0][0] : 0;
  a10=cos(a07);
  a10=(a06*a10);
  a10=(a09-a10);
  a08=atan2(a08,a10);
  a10=(a08-a07);
  a10=sin(a10);
  a10=(a06*a10);
  a05=casadi_sq(a05);
  a02=casadi_sq(a02);
  a11=casadi_sq(a03);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=sqrt(a05);
  a10=(a10/a05);
  a05=asin(a10);
  a04=(a04-a05);
  a05=-3.1415926535897931e+00;
  a04=(a04+a05);
  a02=cos(a04);
  a02=(a00*a02);
  a11=(a04+a01);
  a12=cos(a11);
  a12=(a03*a12);
  a13=(a02-a12);
  a14=arg[0]? arg[0][4] : 0;
  a15=(a07-a08);
  a16=sin(a15);
  a16=(a06*a16);
  a16=(a14+a16);
  a17=(a13*a16);
  if (res[0]!=0) res[0][0]=a17;
  a17=(-a08);
  a17=sin(a17);
  a17=(a09*a17);
  if (res[0]!=0) res[0][1]=a17;
  if (res[0]!=0) res[0][2]=a02;
  a02=casadi_sq(a14);
  if (res[0]!=0) res[0][3]=a02;
  a08=cos(a08);
  a08=(a09*a08);
  if (res[0]!=0) res[0][4]=a08;
  if (res[0]!=0) res[0][5]=a12;
  a15=cos(a15);
  a02=(a15*a06);
  if (res[0]!=0) res[0][6]=a02;
  if (res[0]!=0) res[0][7]=a13;
  if (res[0]!=0) res[0][8]=a15;
  a04=(-a04);
  a04=sin(a04);
  a04=(a00*a04);
  a14=(a14+a04);
  a11=(-a11);
  a11=sin(a11);
  a11=(a03*a11);
  a14=(a14-a11);
  if (res[0]!=0) res[0][9]=a14;
  if (res[0]!=0) res[0][10]=a16;
  a16=arg[1]? arg[1][0] : 0;
  a14=3.;
  a11=arg[1]? arg[1][1] : 0;
  a04=(a14*a11);
  a04=(a16+a04);
  if (res[0]!=0) res[0][11]=a04;
  a08=(a08*a11);
  a02=(a02*a11);
  a08=(a08+a02);
  a02=(a13*a08);
  if (res[0]!=0) res[0][12]=a02;
  a02=arg[1]? arg[1][2] : 0;
  a02=(a16*a02);
  a12=(a12*a16);
  a02=(a02-a12);
  a12=(a13*a11);
  a12=(a02+a12);
  if (res[0]!=0) res[0][13]=a12;
  a13=(a13*a11);
  a02=(a02+a13);
  if (res[0]!=0) res[0][14]=a02;
  if (res[0]!=0) res[0][15]=a08;
  a10=casadi_fabs(a10);
  a08=1.;
  a10=(a10<=a08);
  a10=(!a10);
  a02=2.;
  a10=(a10?a02:0);
  if (res[0]!=0) res[0][16]=a10;
  a10=256.;
  a02=arg[2]? arg[2][0] : 0;
  a13=0.;
  a02=(a02==a13);
  a11=(a02?a08:0);
  a02=(!a02);
  a05=(a01+a05);
  a12=sin(a07);
  a12=(a12*a06);
  a12=(-a12);
  a16=cos(a07);
  a16=(a06*a16);
  a09=(a09-a16);
  a12=atan2(a12,a09);
  a07=(a12-a07);
  a07=sin(a07);
  a06=(a06*a07);
  a07=cos(a01);
  a07=(a03*a07);
  a00=(a00-a07);
  a07=casadi_sq(a00);
  a01=sin(a01);
  a09=casadi_sq(a01);
  a16=casadi_sq(a03);
  a09=(a09*a16);
  a07=(a07+a09);
  a07=sqrt(a07);
  a06=(a06/a07);
  a06=asin(a06);
  a01=(a01*a03);
  a01=atan2(a01,a00);
  a06=(a06-a01);
  a05=(a05-a06);
  a05=(a05-a12);
  a05=casadi_fabs(a05);
  a12=casadi_inf;
  a05=(a05<a12);
  a05=(a05?a08:0);
  a02=(a02?a05:0);
  a11=(a11+a02);
  a08=(a08-a11);
  a10=(a10*a08);
  if (res[0]!=0) res[0][17]=a10;
  a10=arg[4]? arg[4][0] : 0;
  a10=(a13<a10);
  a08=arg[4]? arg[4][1] : 0;
  a08=(a13<a08);
  a10=(a10&&a08);
  a08=arg[4]? arg[4][2] : 0;
  a13=(a13<a08);
  a10=(a10&&a13);
  if (res[0]!=0) res[0][18]=a10;
  a10=(!a10);
  a10=(a10?a14:0);
  if (res[0]!=0) res[0][19]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f83(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_zero_A_bogie_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_A_bogie_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_A_bogie_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_A_bogie_forward_consts_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_A_bogie_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_zero_A_bogie_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_A_bogie_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_A_bogie_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_A_bogie_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_A_bogie_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s56;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_A_bogie_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_rocker_forward:(c[52],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f84(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a04=1.;
  a05=(a02?a04:0);
  a01=(a00-a01);
  a06=casadi_sq(a01);
  a07=arg[0]? arg[0][0] : 0;
  a06=(a06/a07);
  a06=(a04-a06);
  a06=sqrt(a06);
  a06=(a03?a06:0);
  a05=(a05+a06);
  a06=(a05*a00);
  a07=(a01/a00);
  a08=casadi_sq(a07);
  a09=(a06*a08);
  a10=arg[0]? arg[0][1] : 0;
  a11=(a08*a10);
  a09=(a09+a11);
  a09=(a03?a09:0);
  a09=(a03?a09:0);
  a11=casadi_sq(a05);
  a12=(a11*a10);
  a09=(a09+a12);
  a12=(a05*a11);
  a12=(a00*a12);
  a09=(a09+a12);
  a12=arg[0]? arg[0][2] : 0;
  a13=(a08*a12);
  a13=(-a13);
  a13=(a03?a13:0);
  a13=(a03?a13:0);
  a09=(a09+a13);
  a13=(a11*a12);
  a09=(a09-a13);
  a13=arg[0]? arg[0][3] : 0;
  a13=(a09*a13);
  a14=arg[0]? arg[0][5] : 0;
  a15=arg[0]? arg[0][4] : 0;
  a15=(a09*a15);
  a16=(a14*a15);
  a16=(a13-a16);
  a17=arg[0]? arg[0][6] : 0;
  a18=(a03?a08:0);
  a18=(a03?a18:0);
  a18=(a18+a11);
  a17=(a17*a18);
  a19=arg[1]? arg[1][1] : 0;
  a17=(a17*a19);
  a16=(a16-a17);
  a17=(a03?a01:0);
  a20=arg[0]? arg[0][7] : 0;
  a17=(a17+a20);
  a21=arg[0]? arg[0][8] : 0;
  a17=(a17-a21);
  a21=(a07*a17);
  a21=(-a21);
  a21=(a03?a21:0);
  a06=(a06+a10);
  a06=(a06-a12);
  a22=(a05*a06);
  a21=(a21-a22);
  a22=(a04+a21);
  a23=(a05*a14);
  a24=arg[0]? arg[0][9] : 0;
  a06=(a07*a06);
  a06=(a03?a06:0);
  a17=(a05*a17);
  a06=(a06-a17);
  a06=(a07*a06);
  a17=(a24*a06);
  a17=(a03?a17:0);
  a17=(a23+a17);
  a22=(a22*a17);
  a17=(a05*a24);
  a25=arg[0]? arg[0][10] : 0;
  a26=(a07*a25);
  a26=(a26*a19);
  a26=(a03?a26:0);
  a26=(a21+a26);
  a26=(a17*a26);
  a22=(a22-a26);
  a21=(a24*a21);
  a21=(a14+a21);
  a06=(a06*a21);
  a06=(-a06);
  a06=(a03?a06:0);
  a22=(a22+a06);
  a06=(a05*a25);
  a06=(a06*a19);
  a21=-1.;
  a26=(a07*a24);
  a27=(a03?a26:0);
  a21=(a21+a27);
  a06=(a06*a21);
  a22=(a22+a06);
  a06=(a16/a22);
  if (res[0]!=0) res[0][0]=a06;
  a15=(a15*a24);
  a15=(a15-a13);
  a13=(a24*a18);
  a06=arg[0]? arg[0][11] : 0;
  a21=(a13*a06);
  a15=(a15+a21);
  a21=(a15/a22);
  if (res[0]!=0) res[0][1]=a21;
  a21=(a07*a06);
  a27=arg[0]? arg[0][12] : 0;
  a21=(a21*a27);
  a21=(-a21);
  a21=(a03?a21:0);
  a28=(a21/a22);
  if (res[0]!=0) res[0][2]=a28;
  a05=(a05*a27);
  a06=(a05*a06);
  a28=(a06/a22);
  a28=(-a28);
  if (res[0]!=0) res[0][3]=a28;
  a18=(a18*a25);
  a19=(a19*a18);
  a19=(a09+a19);
  a18=(a19/a22);
  a18=(-a18);
  if (res[1]!=0) res[1][0]=a18;
  a13=(a09+a13);
  a18=(a13/a22);
  if (res[1]!=0) res[1][1]=a18;
  a27=(a27*a07);
  a27=(-a27);
  a27=(a03?a27:0);
  a18=(a27/a22);
  if (res[1]!=0) res[1][2]=a18;
  a18=(a05/a22);
  a18=(-a18);
  if (res[1]!=0) res[1][3]=a18;
  a18=arg[0]? arg[0][13] : 0;
  a18=(a09*a18);
  a01=(a01*a11);
  a25=(a20*a08);
  a25=(a03?a25:0);
  a01=(a01+a25);
  a01=(a03?a01:0);
  a25=(a20*a11);
  a01=(a01+a25);
  a25=(a07*a08);
  a25=(a00*a25);
  a25=(a03?a25:0);
  a25=(a03?a25:0);
  a25=(a03?a25:0);
  a01=(a01+a25);
  a25=arg[0]? arg[0][14] : 0;
  a28=(a25*a08);
  a28=(-a28);
  a28=(a03?a28:0);
  a28=(a03?a28:0);
  a01=(a01+a28);
  a28=(a25*a11);
  a01=(a01-a28);
  a28=(a14*a01);
  a29=(a18+a28);
  a30=(a29/a22);
  if (res[1]!=0) res[1][4]=a30;
  a24=(a24*a01);
  a18=(a18+a24);
  a01=(a18/a22);
  a01=(-a01);
  if (res[1]!=0) res[1][5]=a01;
  a14=(a07*a14);
  a01=(a25*a14);
  a30=(a20*a26);
  a01=(a01+a30);
  a30=arg[0]? arg[0][15] : 0;
  a31=(a08*a30);
  a31=(a03?a31:0);
  a01=(a01+a31);
  a01=(a03?a01:0);
  a30=(a30*a11);
  a01=(a01+a30);
  a30=(a17*a10);
  a01=(a01+a30);
  a30=(a23*a12);
  a01=(a01+a30);
  a30=(a25*a26);
  a30=(-a30);
  a30=(a03?a30:0);
  a01=(a01+a30);
  a30=(a20*a14);
  a30=(-a30);
  a30=(a03?a30:0);
  a01=(a01+a30);
  a30=arg[0]? arg[0][16] : 0;
  a08=(a08*a30);
  a08=(-a08);
  a08=(a03?a08:0);
  a08=(a03?a08:0);
  a01=(a01+a08);
  a08=(a17*a12);
  a01=(a01-a08);
  a30=(a30*a11);
  a01=(a01-a30);
  a30=(a23*a10);
  a01=(a01-a30);
  a30=(a01/a22);
  if (res[1]!=0) res[1][6]=a30;
  a11=(a25*a23);
  a08=(a20*a17);
  a11=(a11+a08);
  a08=(a26*a12);
  a08=(a03?a08:0);
  a11=(a11+a08);
  a08=(a14*a10);
  a08=(a03?a08:0);
  a11=(a11+a08);
  a25=(a25*a17);
  a11=(a11-a25);
  a20=(a20*a23);
  a11=(a11-a20);
  a26=(a26*a10);
  a26=(-a26);
  a26=(a03?a26:0);
  a11=(a11+a26);
  a14=(a14*a12);
  a14=(-a14);
  a14=(a03?a14:0);
  a11=(a11+a14);
  a14=(a11/a22);
  if (res[1]!=0) res[1][7]=a14;
  a12=arg[0]? arg[0][17] : 0;
  a09=(a09*a12);
  a28=(a09+a28);
  a12=(a28/a22);
  if (res[1]!=0) res[1][8]=a12;
  a09=(a09+a24);
  a24=(a09/a22);
  a24=(-a24);
  if (res[1]!=0) res[1][9]=a24;
  if (res[1]!=0) res[1][10]=a30;
  if (res[1]!=0) res[1][11]=a14;
  a14=0.;
  if (res[1]!=0) res[1][12]=a14;
  if (res[1]!=0) res[1][13]=a14;
  if (res[1]!=0) res[1][14]=a14;
  if (res[1]!=0) res[1][15]=a14;
  a30=arg[0]? arg[0][19] : 0;
  a24=arg[5]? arg[5][0] : 0;
  a12=arg[0]? arg[0][18] : 0;
  a24=(a24+a12);
  a12=casadi_fmax(a14,a24);
  a30=(a30?a12:0);
  a12=arg[0]? arg[0][20] : 0;
  a12=(a12?a24:0);
  a30=(a30+a12);
  if (res[2]!=0) res[2][0]=a30;
  a12=-1.5707963267948966e+00;
  a02=(a02?a12:0);
  a07=acos(a07);
  a07=(-a07);
  a03=(a03?a07:0);
  a02=(a02+a03);
  a03=(-a02);
  if (res[3]!=0) res[3][0]=a03;
  a07=arg[0]? arg[0][21] : 0;
  if (res[4]!=0) res[4][0]=a07;
  a07=arg[0]? arg[0][22] : 0;
  if (res[4]!=0) res[4][1]=a07;
  a07=arg[0]? arg[0][23] : 0;
  if (res[4]!=0) res[4][2]=a07;
  a07=arg[0]? arg[0][24] : 0;
  if (res[4]!=0) res[4][3]=a07;
  a07=arg[0]? arg[0][25] : 0;
  if (res[5]!=0) res[5][0]=a07;
  if (res[6]!=0) res[6][0]=a14;
  if (res[6]!=0) res[6][1]=a00;
  a07=arg[0]? arg[0][26] : 0;
  if (res[6]!=0) res[6][2]=a07;
  a07=arg[0]? arg[0][27] : 0;
  if (res[6]!=0) res[6][3]=a07;
  a07=arg[0]? arg[0][28] : 0;
  if (res[6]!=0) res[6][4]=a07;
  a07=arg[0]? arg[0][29] : 0;
  if (res[6]!=0) res[6][5]=a07;
  a07=arg[0]? arg[0][30] : 0;
  if (res[6]!=0) res[6][6]=a07;
  a07=arg[0]? arg[0][31] : 0;
  if (res[6]!=0) res[6][7]=a07;
  a07=arg[0]? arg[0][32] : 0;
  if (res[6]!=0) res[6][8]=a07;
  a07=arg[0]? arg[0][33] : 0;
  if (res[6]!=0) res[6][9]=a07;
  a07=arg[0]? arg[0][34] : 0;
  if (res[7]!=0) res[7][0]=a07;
  a07=arg[0]? arg[0][35] : 0;
  if (res[7]!=0) res[7][1]=a07;
  if (res[8]!=0) res[8][0]=a14;
  if (res[8]!=0) res[8][1]=a04;
  a07=arg[0]? arg[0][36] : 0;
  if (res[8]!=0) res[8][2]=a07;
  if (res[8]!=0) res[8][3]=a14;
  if (res[8]!=0) res[8][4]=a14;
  if (res[8]!=0) res[8][5]=a04;
  a07=arg[0]? arg[0][37] : 0;
  if (res[8]!=0) res[8][6]=a07;
  if (res[8]!=0) res[8][7]=a14;
  a03=sin(a03);
  a07=(-a03);
  if (res[8]!=0) res[8][8]=a07;
  a02=cos(a02);
  if (res[8]!=0) res[8][9]=a02;
  if (res[8]!=0) res[8][10]=a14;
  a07=arg[0]? arg[0][38] : 0;
  a12=(a03*a00);
  a07=(a07+a12);
  a12=(a02*a07);
  a00=(a02*a00);
  a24=arg[0]? arg[0][39] : 0;
  a00=(a00+a24);
  a24=arg[0]? arg[0][40] : 0;
  a00=(a00-a24);
  a24=(a03*a00);
  a12=(a12-a24);
  if (res[8]!=0) res[8][11]=a12;
  if (res[8]!=0) res[8][12]=a04;
  if (res[8]!=0) res[8][13]=a14;
  a12=arg[0]? arg[0][41] : 0;
  if (res[8]!=0) res[8][14]=a12;
  if (res[8]!=0) res[8][15]=a14;
  if (res[8]!=0) res[8][16]=a04;
  if (res[8]!=0) res[8][17]=a14;
  a12=arg[0]? arg[0][42] : 0;
  if (res[8]!=0) res[8][18]=a12;
  if (res[8]!=0) res[8][19]=a14;
  if (res[8]!=0) res[8][20]=a02;
  if (res[8]!=0) res[8][21]=a03;
  if (res[8]!=0) res[8][22]=a14;
  a03=(a03*a07);
  a02=(a02*a00);
  a03=(a03+a02);
  if (res[8]!=0) res[8][23]=a03;
  if (res[9]!=0) res[9][0]=a14;
  a03=arg[0]? arg[0][43] : 0;
  if (res[9]!=0) res[9][1]=a03;
  a03=arg[0]? arg[0][44] : 0;
  a03=(a30-a03);
  a02=arg[0]? arg[0][45] : 0;
  a03=(a03-a02);
  if (res[9]!=0) res[9][2]=a03;
  a03=arg[0]? arg[0][48] : 0;
  a02=arg[0]? arg[0][46] : 0;
  a30=(a30+a02);
  a02=arg[0]? arg[0][47] : 0;
  a30=(a30+a02);
  a03=(a03-a30);
  if (res[9]!=0) res[9][3]=a03;
  if (res[10]!=0) res[10][0]=a14;
  a03=arg[0]? arg[0][49] : 0;
  if (res[10]!=0) res[10][1]=a03;
  if (res[11]!=0) res[11][0]=a04;
  if (res[11]!=0) res[11][1]=a04;
  a03=arg[0]? arg[0][50] : 0;
  a30=128.;
  a14=(a22!=a14);
  a22=casadi_fabs(a22);
  a02=casadi_inf;
  a22=(a22<a02);
  a11=casadi_fabs(a11);
  a11=(a11<a02);
  a01=casadi_fabs(a01);
  a01=(a01<a02);
  a09=casadi_fabs(a09);
  a09=(a09<a02);
  a28=casadi_fabs(a28);
  a28=(a28<a02);
  a18=casadi_fabs(a18);
  a18=(a18<a02);
  a29=casadi_fabs(a29);
  a29=(a29<a02);
  a05=casadi_fabs(a05);
  a05=(a05<a02);
  a27=casadi_fabs(a27);
  a27=(a27<a02);
  a13=casadi_fabs(a13);
  a13=(a13<a02);
  a19=casadi_fabs(a19);
  a19=(a19<a02);
  a06=casadi_fabs(a06);
  a06=(a06<a02);
  a21=casadi_fabs(a21);
  a21=(a21<a02);
  a15=casadi_fabs(a15);
  a15=(a15<a02);
  a16=casadi_fabs(a16);
  a16=(a16<a02);
  a16=(a16?a04:0);
  a15=(a15?a16:0);
  a21=(a21?a15:0);
  a06=(a06?a21:0);
  a19=(a19?a06:0);
  a13=(a13?a19:0);
  a27=(a27?a13:0);
  a05=(a05?a27:0);
  a29=(a29?a05:0);
  a18=(a18?a29:0);
  a18=(a01?a18:0);
  a18=(a11?a18:0);
  a28=(a28?a18:0);
  a09=(a09?a28:0);
  a01=(a01?a09:0);
  a11=(a11?a01:0);
  a22=(a22?a11:0);
  a14=(a14?a22:0);
  a04=(a04-a14);
  a30=(a30*a04);
  a03=(a03+a30);
  a30=arg[0]? arg[0][51] : 0;
  a03=(a03+a30);
  if (res[12]!=0) res[12][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f84(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s59;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_C_rocker_forward:(c[52x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f85(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=52;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f85(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_C_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s60;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 32;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 32*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_C_rocker_forward:(c[52x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f86(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f84(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=52;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f86(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_C_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s61;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 32;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 32*sizeof(casadi_real);
  return 0;
}

/* step_phase_C_rocker_forward_consts:(geom[7],loads[3],spring[2])->(c[52]) */
static int casadi_f87(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a01);
  a06=(a03*a06);
  a06=(a05-a06);
  a04=atan2(a04,a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][5] : 0;
  a09=sin(a08);
  a09=(a09*a07);
  a09=(-a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=cos(a08);
  a11=(a07*a11);
  a11=(a10-a11);
  a09=atan2(a09,a11);
  a11=(a09-a08);
  a12=sin(a11);
  a12=(a07*a12);
  a06=casadi_sq(a06);
  a02=casadi_sq(a02);
  a13=casadi_sq(a03);
  a02=(a02*a13);
  a06=(a06+a02);
  a06=sqrt(a06);
  a06=(a12/a06);
  a02=asin(a06);
  a13=(a04-a02);
  a14=-3.1415926535897931e+00;
  a13=(a13+a14);
  a15=(a13+a01);
  a16=cos(a15);
  a17=(a16*a03);
  if (res[0]!=0) res[0][1]=a17;
  a18=cos(a13);
  a18=(a05*a18);
  if (res[0]!=0) res[0][2]=a18;
  a19=(a08-a09);
  a20=cos(a19);
  a21=arg[1]? arg[1][1] : 0;
  a22=(a20*a21);
  a22=(a22*a07);
  a23=cos(a09);
  a24=(a23*a21);
  a24=(a24*a10);
  a22=(a22+a24);
  if (res[0]!=0) res[0][3]=a22;
  a22=arg[1]? arg[1][0] : 0;
  a24=3.;
  a25=(a24*a21);
  a25=(a22+a25);
  if (res[0]!=0) res[0][4]=a25;
  a25=(a20*a07);
  if (res[0]!=0) res[0][5]=a25;
  a26=arg[1]? arg[1][2] : 0;
  a27=(a22*a26);
  a18=(a18-a17);
  a18=(a21*a18);
  a27=(a27+a18);
  a16=(a16*a22);
  a16=(a16*a03);
  a27=(a27-a16);
  a16=(a20*a27);
  if (res[0]!=0) res[0][6]=a16;
  a16=(-a13);
  a16=sin(a16);
  a16=(a05*a16);
  if (res[0]!=0) res[0][7]=a16;
  a16=(-a15);
  a18=sin(a16);
  a17=(a18*a03);
  if (res[0]!=0) res[0][8]=a17;
  a23=(a23*a10);
  if (res[0]!=0) res[0][9]=a23;
  if (res[0]!=0) res[0][10]=a20;
  if (res[0]!=0) res[0][11]=a27;
  a27=(a23-a25);
  if (res[0]!=0) res[0][12]=a27;
  a27=(-a09);
  a20=sin(a27);
  a20=(a10*a20);
  a20=(a00+a20);
  if (res[0]!=0) res[0][13]=a20;
  a18=(a18*a03);
  if (res[0]!=0) res[0][14]=a18;
  a23=(a23*a00);
  if (res[0]!=0) res[0][15]=a23;
  a25=(a25*a00);
  if (res[0]!=0) res[0][16]=a25;
  a19=sin(a19);
  a19=(a07*a19);
  a19=(a00+a19);
  if (res[0]!=0) res[0][17]=a19;
  a19=arg[2]? arg[2][0] : 0;
  a25=0.;
  a23=(a19==a25);
  a23=(!a23);
  a18=(a01+a14);
  a20=asin(a06);
  a17=(a20-a04);
  a18=(a18-a17);
  a18=(a18-a09);
  a14=(a01+a14);
  a28=sin(a08);
  a28=(a28*a07);
  a28=(-a28);
  a29=cos(a08);
  a29=(a07*a29);
  a29=(a10-a29);
  a28=atan2(a28,a29);
  a29=(a28-a08);
  a29=sin(a29);
  a29=(a07*a29);
  a30=cos(a01);
  a30=(a03*a30);
  a30=(a05-a30);
  a31=casadi_sq(a30);
  a32=sin(a01);
  a33=casadi_sq(a32);
  a34=casadi_sq(a03);
  a33=(a33*a34);
  a31=(a31+a33);
  a31=sqrt(a31);
  a29=(a29/a31);
  a29=asin(a29);
  a32=(a32*a03);
  a32=atan2(a32,a30);
  a29=(a29-a32);
  a14=(a14-a29);
  a14=(a14-a28);
  a28=(a18-a14);
  a28=(a28*a19);
  a23=(a23?a28:0);
  if (res[0]!=0) res[0][18]=a23;
  a23=arg[2]? arg[2][1] : 0;
  a23=(a25<a23);
  if (res[0]!=0) res[0][19]=a23;
  a23=(!a23);
  if (res[0]!=0) res[0][20]=a23;
  if (res[0]!=0) res[0][21]=a27;
  a23=(-a11);
  if (res[0]!=0) res[0][22]=a23;
  a23=(-a13);
  if (res[0]!=0) res[0][23]=a23;
  if (res[0]!=0) res[0][24]=a16;
  if (res[0]!=0) res[0][25]=a18;
  a18=cos(a09);
  a18=(a10*a18);
  a11=cos(a11);
  a11=(a07*a11);
  a11=(a18-a11);
  if (res[0]!=0) res[0][26]=a11;
  a11=sin(a09);
  a11=(a10*a11);
  a11=(a00-a11);
  a12=(a12+a11);
  if (res[0]!=0) res[0][27]=a12;
  a04=(a04+a01);
  a20=(a04-a20);
  a01=cos(a20);
  a01=(a03*a01);
  a01=(a18-a01);
  a12=cos(a17);
  a12=(a05*a12);
  a12=(a01+a12);
  if (res[0]!=0) res[0][28]=a12;
  a20=sin(a20);
  a20=(a03*a20);
  a20=(a11+a20);
  a17=sin(a17);
  a17=(a05*a17);
  a17=(a20+a17);
  if (res[0]!=0) res[0][29]=a17;
  if (res[0]!=0) res[0][30]=a01;
  if (res[0]!=0) res[0][31]=a20;
  if (res[0]!=0) res[0][32]=a18;
  if (res[0]!=0) res[0][33]=a11;
  a11=3.1415926535897931e+00;
  a11=(a11-a09);
  if (res[0]!=0) res[0][34]=a11;
  a02=(a02+a04);
  a02=(-a02);
  if (res[0]!=0) res[0][35]=a02;
  a02=cos(a09);
  a02=(a10*a02);
  a04=(-a02);
  if (res[0]!=0) res[0][36]=a04;
  a08=(a08-a09);
  a09=cos(a08);
  a09=(a07*a09);
  a04=(-a09);
  if (res[0]!=0) res[0][37]=a04;
  a15=cos(a15);
  a04=(a15*a03);
  a11=cos(a13);
  a11=(a05*a11);
  a18=(a04-a11);
  if (res[0]!=0) res[0][38]=a18;
  a13=(-a13);
  a13=sin(a13);
  a05=(a05*a13);
  if (res[0]!=0) res[0][39]=a05;
  a16=sin(a16);
  a16=(a03*a16);
  if (res[0]!=0) res[0][40]=a16;
  a27=sin(a27);
  a10=(a10*a27);
  a10=(a00+a10);
  if (res[0]!=0) res[0][41]=a10;
  a08=sin(a08);
  a07=(a07*a08);
  a00=(a00+a07);
  if (res[0]!=0) res[0][42]=a00;
  a24=(a24*a21);
  a24=(a22+a24);
  if (res[0]!=0) res[0][43]=a24;
  a09=(a09*a21);
  if (res[0]!=0) res[0][44]=a09;
  a02=(a02*a21);
  if (res[0]!=0) res[0][45]=a02;
  a26=(a22*a26);
  if (res[0]!=0) res[0][46]=a26;
  a11=(a11-a04);
  a21=(a21*a11);
  if (res[0]!=0) res[0][47]=a21;
  a15=(a15*a22);
  a15=(a15*a03);
  if (res[0]!=0) res[0][48]=a15;
  a15=(-a06);
  if (res[0]!=0) res[0][49]=a15;
  a06=casadi_fabs(a06);
  a15=1.;
  a06=(a06<=a15);
  a06=(!a06);
  a03=2.;
  a06=(a06?a03:0);
  if (res[0]!=0) res[0][50]=a06;
  a06=256.;
  a19=(a19==a25);
  a25=(a19?a15:0);
  a19=(!a19);
  a14=casadi_fabs(a14);
  a03=casadi_inf;
  a14=(a14<a03);
  a14=(a14?a15:0);
  a19=(a19?a14:0);
  a25=(a25+a19);
  a15=(a15-a25);
  a06=(a06*a15);
  if (res[0]!=0) res[0][51]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f87(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s59;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_rocker_forward:(c[23],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f88(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[0]? arg[0][18] : 0;
  a02=128.;
  a03=1.;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[5]? arg[5][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a05=(a04-a05);
  a08=(a05/a04);
  a09=(a07?a05:0);
  a10=arg[0]? arg[0][0] : 0;
  a09=(a09+a10);
  a11=arg[0]? arg[0][1] : 0;
  a09=(a09-a11);
  a11=(a08*a09);
  a11=(-a11);
  a11=(a07?a11:0);
  a06=(a06?a03:0);
  a12=casadi_sq(a05);
  a13=arg[0]? arg[0][2] : 0;
  a12=(a12/a13);
  a12=(a03-a12);
  a12=sqrt(a12);
  a12=(a07?a12:0);
  a06=(a06+a12);
  a12=(a06*a04);
  a13=arg[0]? arg[0][3] : 0;
  a14=(a12+a13);
  a15=arg[0]? arg[0][4] : 0;
  a14=(a14-a15);
  a16=(a06*a14);
  a11=(a11-a16);
  a16=(a03+a11);
  a17=arg[0]? arg[0][5] : 0;
  a18=(a06*a17);
  a19=arg[0]? arg[0][6] : 0;
  a14=(a08*a14);
  a14=(a07?a14:0);
  a09=(a06*a09);
  a14=(a14-a09);
  a14=(a08*a14);
  a09=(a19*a14);
  a09=(a07?a09:0);
  a09=(a18+a09);
  a16=(a16*a09);
  a09=(a06*a19);
  a20=arg[0]? arg[0][7] : 0;
  a21=(a08*a20);
  a22=arg[1]? arg[1][1] : 0;
  a21=(a21*a22);
  a21=(a07?a21:0);
  a21=(a11+a21);
  a21=(a09*a21);
  a16=(a16-a21);
  a11=(a19*a11);
  a11=(a17+a11);
  a14=(a14*a11);
  a14=(-a14);
  a14=(a07?a14:0);
  a16=(a16+a14);
  a14=(a06*a20);
  a14=(a14*a22);
  a11=-1.;
  a21=(a08*a19);
  a23=(a07?a21:0);
  a11=(a11+a23);
  a14=(a14*a11);
  a16=(a16+a14);
  a14=0.;
  a11=(a16!=a14);
  a23=casadi_fabs(a16);
  a24=casadi_inf;
  a23=(a23<a24);
  a25=arg[0]? arg[0][8] : 0;
  a26=(a25*a18);
  a27=(a10*a09);
  a26=(a26+a27);
  a27=(a21*a15);
  a27=(a07?a27:0);
  a26=(a26+a27);
  a27=(a08*a17);
  a28=(a27*a13);
  a28=(a07?a28:0);
  a26=(a26+a28);
  a28=(a25*a09);
  a26=(a26-a28);
  a28=(a10*a18);
  a26=(a26-a28);
  a28=(a21*a13);
  a28=(-a28);
  a28=(a07?a28:0);
  a26=(a26+a28);
  a28=(a27*a15);
  a28=(-a28);
  a28=(a07?a28:0);
  a26=(a26+a28);
  a28=casadi_fabs(a26);
  a28=(a28<a24);
  a29=(a25*a27);
  a30=(a10*a21);
  a29=(a29+a30);
  a30=casadi_sq(a08);
  a31=arg[0]? arg[0][9] : 0;
  a32=(a30*a31);
  a32=(a07?a32:0);
  a29=(a29+a32);
  a29=(a07?a29:0);
  a32=casadi_sq(a06);
  a31=(a31*a32);
  a29=(a29+a31);
  a31=(a09*a13);
  a29=(a29+a31);
  a31=(a18*a15);
  a29=(a29+a31);
  a21=(a25*a21);
  a21=(-a21);
  a21=(a07?a21:0);
  a29=(a29+a21);
  a27=(a10*a27);
  a27=(-a27);
  a27=(a07?a27:0);
  a29=(a29+a27);
  a27=arg[0]? arg[0][10] : 0;
  a21=(a30*a27);
  a21=(-a21);
  a21=(a07?a21:0);
  a21=(a07?a21:0);
  a29=(a29+a21);
  a09=(a09*a15);
  a29=(a29-a09);
  a27=(a27*a32);
  a29=(a29-a27);
  a18=(a18*a13);
  a29=(a29-a18);
  a18=casadi_fabs(a29);
  a18=(a18<a24);
  a12=(a12*a30);
  a27=(a30*a13);
  a12=(a12+a27);
  a12=(a07?a12:0);
  a12=(a07?a12:0);
  a13=(a32*a13);
  a12=(a12+a13);
  a13=(a06*a32);
  a13=(a04*a13);
  a12=(a12+a13);
  a13=(a30*a15);
  a13=(-a13);
  a13=(a07?a13:0);
  a13=(a07?a13:0);
  a12=(a12+a13);
  a15=(a32*a15);
  a12=(a12-a15);
  a15=arg[0]? arg[0][11] : 0;
  a15=(a12*a15);
  a05=(a05*a32);
  a13=(a10*a30);
  a13=(a07?a13:0);
  a05=(a05+a13);
  a05=(a07?a05:0);
  a10=(a10*a32);
  a05=(a05+a10);
  a10=(a08*a30);
  a04=(a04*a10);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a05=(a05+a04);
  a04=(a25*a30);
  a04=(-a04);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a05=(a05+a04);
  a25=(a25*a32);
  a05=(a05-a25);
  a25=(a19*a05);
  a04=(a15+a25);
  a10=casadi_fabs(a04);
  a10=(a10<a24);
  a05=(a17*a05);
  a15=(a15+a05);
  a13=casadi_fabs(a15);
  a13=(a13<a24);
  a27=arg[0]? arg[0][12] : 0;
  a27=(a12*a27);
  a25=(a27+a25);
  a09=casadi_fabs(a25);
  a09=(a09<a24);
  a27=(a27+a05);
  a05=casadi_fabs(a27);
  a05=(a05<a24);
  a21=arg[0]? arg[0][13] : 0;
  a31=(a06*a21);
  a33=casadi_fabs(a31);
  a33=(a33<a24);
  a34=(a21*a08);
  a35=(-a34);
  a35=(a07?a35:0);
  a35=casadi_fabs(a35);
  a35=(a35<a24);
  a30=(a07?a30:0);
  a30=(a07?a30:0);
  a30=(a30+a32);
  a32=(a19*a30);
  a36=(a12+a32);
  a37=casadi_fabs(a36);
  a37=(a37<a24);
  a20=(a30*a20);
  a20=(a22*a20);
  a20=(a12+a20);
  a38=casadi_fabs(a20);
  a38=(a38<a24);
  a39=arg[0]? arg[0][14] : 0;
  a40=(a31*a39);
  a41=casadi_fabs(a40);
  a41=(a41<a24);
  a42=(a08*a39);
  a42=(a42*a21);
  a42=(-a42);
  a42=(a07?a42:0);
  a21=casadi_fabs(a42);
  a21=(a21<a24);
  a43=arg[0]? arg[0][15] : 0;
  a43=(a12*a43);
  a19=(a43*a19);
  a44=arg[0]? arg[0][16] : 0;
  a12=(a12*a44);
  a19=(a19-a12);
  a32=(a32*a39);
  a19=(a19+a32);
  a32=casadi_fabs(a19);
  a32=(a32<a24);
  a17=(a17*a43);
  a12=(a12-a17);
  a17=arg[0]? arg[0][17] : 0;
  a17=(a17*a30);
  a17=(a17*a22);
  a12=(a12-a17);
  a17=casadi_fabs(a12);
  a17=(a17<a24);
  a17=(a17?a03:0);
  a32=(a32?a17:0);
  a21=(a21?a32:0);
  a41=(a41?a21:0);
  a38=(a38?a41:0);
  a37=(a37?a38:0);
  a35=(a35?a37:0);
  a33=(a33?a35:0);
  a05=(a05?a33:0);
  a09=(a09?a05:0);
  a09=(a18?a09:0);
  a09=(a28?a09:0);
  a13=(a13?a09:0);
  a10=(a10?a13:0);
  a18=(a18?a10:0);
  a28=(a28?a18:0);
  a23=(a23?a28:0);
  a11=(a11?a23:0);
  a03=(a03-a11);
  a02=(a02*a03);
  a01=(a01+a02);
  a02=arg[0]? arg[0][19] : 0;
  a01=(a01+a02);
  a02=(a01==a14);
  a02=(!a02);
  a03=casadi_nan;
  a02=(a02?a03:0);
  a03=(a00+a02);
  if (res[0]!=0) res[0][0]=a03;
  a11=arg[7]? arg[7][1] : 0;
  a23=(a11+a02);
  if (res[0]!=0) res[0][1]=a23;
  a28=(a26*a00);
  a18=arg[0]? arg[0][21] : 0;
  a10=arg[6]? arg[6][0] : 0;
  a13=arg[0]? arg[0][20] : 0;
  a10=(a10+a13);
  a13=casadi_fmax(a14,a10);
  a18=(a18?a13:0);
  a13=arg[0]? arg[0][22] : 0;
  a13=(a13?a10:0);
  a18=(a18+a13);
  a31=(a31*a18);
  a28=(a28-a31);
  a26=(a26*a11);
  a28=(a28+a26);
  a28=(a28-a40);
  a28=(a28/a16);
  a28=(a28+a02);
  if (res[0]!=0) res[0][2]=a28;
  a27=(a27*a00);
  a20=(a20*a18);
  a27=(a27-a20);
  a15=(a15*a11);
  a27=(a27+a15);
  a12=(a12+a27);
  a12=(a12/a16);
  a12=(a12+a02);
  if (res[1]!=0) res[1][0]=a12;
  a36=(a36*a18);
  a25=(a25*a00);
  a36=(a36-a25);
  a04=(a04*a11);
  a36=(a36-a04);
  a19=(a19+a36);
  a19=(a19/a16);
  a19=(a19+a02);
  if (res[1]!=0) res[1][1]=a19;
  a34=(a34*a18);
  a34=(-a34);
  a34=(a07?a34:0);
  a00=(a29*a00);
  a34=(a34+a00);
  a29=(a29*a11);
  a34=(a34+a29);
  a42=(a42+a34);
  a42=(a42/a16);
  a42=(a42+a02);
  a16=(a08*a42);
  a16=(a07?a16:0);
  a34=(a06*a28);
  a16=(a16+a34);
  if (res[1]!=0) res[1][2]=a16;
  a08=(a08*a28);
  a07=(a07?a08:0);
  a06=(a42*a06);
  a07=(a07-a06);
  a07=(-a07);
  if (res[2]!=0) res[2][0]=a07;
  if (res[3]!=0) res[3][0]=a18;
  a18=(a12<=a14);
  a18=(!a18);
  a07=arg[4]? arg[4][0] : 0;
  a06=arg[8]? arg[8][0] : 0;
  a08=(a12*a06);
  a08=(a07+a08);
  a18=(a18?a08:0);
  a03=casadi_fabs(a03);
  a18=(a18-a03);
  if (res[4]!=0) res[4][0]=a18;
  if (res[4]!=0) res[4][1]=a12;
  a14=(a19<=a14);
  a14=(!a14);
  a03=(a19*a06);
  a07=(a07+a03);
  a14=(a14?a07:0);
  a23=casadi_fabs(a23);
  a14=(a14-a23);
  if (res[4]!=0) res[4][2]=a14;
  if (res[4]!=0) res[4][3]=a19;
  a06=(a42*a06);
  a28=casadi_fabs(a28);
  a06=(a06-a28);
  if (res[4]!=0) res[4][4]=a06;
  if (res[4]!=0) res[4][5]=a42;
  a18=casadi_fmin(a18,a12);
  a18=casadi_fmin(a18,a14);
  a18=casadi_fmin(a18,a19);
  a18=casadi_fmin(a18,a06);
  a18=casadi_fmin(a18,a42);
  a18=(a18+a02);
  if (res[5]!=0) res[5][0]=a18;
  if (res[6]!=0) res[6][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f88(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s62;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_C_rocker_forward:(c[23x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f89(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f88(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=23;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f89(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_C_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s63;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 45;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 45*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_C_rocker_forward:(c[23x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f90(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f88(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=23;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f90(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_C_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s64;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 45;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 45*sizeof(casadi_real);
  return 0;
}

/* step_contact_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[23]) */
static int casadi_f91(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][2] : 0;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=cos(a01);
  a05=(a03*a05);
  a05=(a00-a05);
  a04=atan2(a04,a05);
  a06=arg[0]? arg[0][1] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=sin(a07);
  a08=(a08*a06);
  a08=(-a08);
  a09=arg[0]? arg[0][0] : 0;
  a10=cos(a07);
  a10=(a06*a10);
  a10=(a09-a10);
  a08=atan2(a08,a10);
  a10=(a08-a07);
  a10=sin(a10);
  a10=(a06*a10);
  a05=casadi_sq(a05);
  a02=casadi_sq(a02);
  a11=casadi_sq(a03);
  a02=(a02*a11);
  a05=(a05+a02);
  a05=sqrt(a05);
  a10=(a10/a05);
  a05=asin(a10);
  a05=(a04-a05);
  a02=-3.1415926535897931e+00;
  a05=(a05+a02);
  a11=(-a05);
  a11=sin(a11);
  a11=(a00*a11);
  if (res[0]!=0) res[0][0]=a11;
  a11=(a05+a01);
  a12=(-a11);
  a12=sin(a12);
  a13=(a12*a03);
  if (res[0]!=0) res[0][1]=a13;
  a13=arg[0]? arg[0][4] : 0;
  a14=casadi_sq(a13);
  if (res[0]!=0) res[0][2]=a14;
  a11=cos(a11);
  a14=(a11*a03);
  if (res[0]!=0) res[0][3]=a14;
  a05=cos(a05);
  a05=(a00*a05);
  if (res[0]!=0) res[0][4]=a05;
  a15=(a07-a08);
  a16=cos(a15);
  a17=(a16*a06);
  if (res[0]!=0) res[0][5]=a17;
  a18=cos(a08);
  a19=(a18*a09);
  if (res[0]!=0) res[0][6]=a19;
  if (res[0]!=0) res[0][7]=a16;
  a12=(a12*a03);
  if (res[0]!=0) res[0][8]=a12;
  a12=(a19*a13);
  if (res[0]!=0) res[0][9]=a12;
  a12=(a17*a13);
  if (res[0]!=0) res[0][10]=a12;
  a15=sin(a15);
  a15=(a06*a15);
  a15=(a13+a15);
  if (res[0]!=0) res[0][11]=a15;
  a15=(-a08);
  a15=sin(a15);
  a15=(a09*a15);
  a13=(a13+a15);
  if (res[0]!=0) res[0][12]=a13;
  a19=(a19-a17);
  if (res[0]!=0) res[0][13]=a19;
  a19=arg[1]? arg[1][0] : 0;
  a17=arg[1]? arg[1][2] : 0;
  a17=(a19*a17);
  a13=arg[1]? arg[1][1] : 0;
  a05=(a05-a14);
  a05=(a13*a05);
  a17=(a17+a05);
  a11=(a11*a19);
  a11=(a11*a03);
  a17=(a17-a11);
  if (res[0]!=0) res[0][14]=a17;
  a11=3.;
  a11=(a11*a13);
  a19=(a19+a11);
  if (res[0]!=0) res[0][15]=a19;
  a19=(a16*a13);
  a19=(a19*a06);
  a18=(a18*a13);
  a18=(a18*a09);
  a19=(a19+a18);
  if (res[0]!=0) res[0][16]=a19;
  a16=(a16*a17);
  if (res[0]!=0) res[0][17]=a16;
  a16=casadi_fabs(a10);
  a17=1.;
  a16=(a16<=a17);
  a16=(!a16);
  a19=2.;
  a16=(a16?a19:0);
  if (res[0]!=0) res[0][18]=a16;
  a16=256.;
  a19=arg[2]? arg[2][0] : 0;
  a18=0.;
  a13=(a19==a18);
  a11=(a13?a17:0);
  a13=(!a13);
  a05=(a01+a02);
  a14=sin(a07);
  a14=(a14*a06);
  a14=(-a14);
  a15=cos(a07);
  a15=(a06*a15);
  a09=(a09-a15);
  a14=atan2(a14,a09);
  a07=(a14-a07);
  a07=sin(a07);
  a06=(a06*a07);
  a07=cos(a01);
  a07=(a03*a07);
  a00=(a00-a07);
  a07=casadi_sq(a00);
  a09=sin(a01);
  a15=casadi_sq(a09);
  a12=casadi_sq(a03);
  a15=(a15*a12);
  a07=(a07+a15);
  a07=sqrt(a07);
  a06=(a06/a07);
  a06=asin(a06);
  a09=(a09*a03);
  a09=atan2(a09,a00);
  a06=(a06-a09);
  a05=(a05-a06);
  a05=(a05-a14);
  a14=casadi_fabs(a05);
  a06=casadi_inf;
  a14=(a14<a06);
  a14=(a14?a17:0);
  a13=(a13?a14:0);
  a11=(a11+a13);
  a17=(a17-a11);
  a16=(a16*a17);
  if (res[0]!=0) res[0][19]=a16;
  a16=(a19==a18);
  a16=(!a16);
  a01=(a01+a02);
  a10=asin(a10);
  a10=(a10-a04);
  a01=(a01-a10);
  a01=(a01-a08);
  a01=(a01-a05);
  a01=(a01*a19);
  a16=(a16?a01:0);
  if (res[0]!=0) res[0][20]=a16;
  a16=arg[2]? arg[2][1] : 0;
  a18=(a18<a16);
  if (res[0]!=0) res[0][21]=a18;
  a18=(!a18);
  if (res[0]!=0) res[0][22]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f91(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s62;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_rocker_forward:(c[35],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f92(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49;
  a00=arg[0]? arg[0][5] : 0;
  a01=arg[1]? arg[1][4] : 0;
  a02=arg[4]? arg[4][0] : 0;
  a03=(a01<=a02);
  a04=(!a03);
  a05=arg[1]? arg[1][2] : 0;
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][0] : 0;
  a07=(a07+a02);
  a08=arg[0]? arg[0][1] : 0;
  a07=(a07/a08);
  a08=asin(a07);
  a09=(a06-a08);
  a10=-3.1415926535897931e+00;
  a09=(a09+a10);
  a10=cos(a09);
  a10=(a05*a10);
  a02=(a01-a02);
  a11=(a02/a01);
  a12=casadi_sq(a11);
  a13=(a10*a12);
  a14=arg[0]? arg[0][3] : 0;
  a15=(a13*a14);
  a15=(a04?a15:0);
  a15=(a04?a15:0);
  a16=1.;
  a17=(a03?a16:0);
  a18=casadi_sq(a02);
  a19=arg[0]? arg[0][4] : 0;
  a18=(a18/a19);
  a18=(a16-a18);
  a18=sqrt(a18);
  a18=(a04?a18:0);
  a17=(a17+a18);
  a18=casadi_sq(a17);
  a19=(a10*a18);
  a20=(a19*a14);
  a15=(a15+a20);
  a20=(a17*a18);
  a20=(a01*a20);
  a21=arg[1]? arg[1][6] : 0;
  a21=(a09+a21);
  a22=cos(a21);
  a23=arg[1]? arg[1][3] : 0;
  a24=(a22*a23);
  a25=(a20*a24);
  a15=(a15+a25);
  a25=(a17*a01);
  a26=(a12*a24);
  a27=(a25*a26);
  a27=(a04?a27:0);
  a27=(a04?a27:0);
  a15=(a15+a27);
  a27=(a10*a20);
  a15=(a15-a27);
  a27=(a13*a25);
  a27=(-a27);
  a27=(a04?a27:0);
  a27=(a04?a27:0);
  a15=(a15+a27);
  a27=(a14*a26);
  a27=(-a27);
  a27=(a04?a27:0);
  a27=(a04?a27:0);
  a15=(a15+a27);
  a27=(a24*a18);
  a28=(a14*a27);
  a15=(a15-a28);
  a15=(a00*a15);
  a28=arg[0]? arg[0][6] : 0;
  a29=arg[2]? arg[2][0] : 0;
  a30=(a24*a29);
  a28=(a28-a30);
  a30=(a10-a24);
  a31=arg[2]? arg[2][1] : 0;
  a32=(a30*a31);
  a28=(a28+a32);
  a32=(a14*a12);
  a33=(a04?a32:0);
  a33=(a04?a33:0);
  a34=(a14*a18);
  a33=(a33+a34);
  a33=(a33-a20);
  a35=(a25*a12);
  a36=(-a35);
  a36=(a04?a36:0);
  a36=(a04?a36:0);
  a33=(a33+a36);
  a36=(a28*a33);
  a15=(a15-a36);
  a36=arg[0]? arg[0][7] : 0;
  a37=(a04?a13:0);
  a37=(a04?a37:0);
  a37=(a37+a19);
  a38=(-a26);
  a38=(a04?a38:0);
  a38=(a04?a38:0);
  a37=(a37+a38);
  a37=(a37-a27);
  a38=(a36*a37);
  a15=(a15-a38);
  a38=arg[0]? arg[0][8] : 0;
  a39=(-a11);
  a39=(a04?a39:0);
  a39=(a38+a39);
  a40=(a17*a39);
  a41=(a11*a38);
  a42=(a30*a41);
  a42=(-a42);
  a42=(a04?a42:0);
  a40=(a40+a42);
  a40=(a11*a40);
  a42=(a11*a30);
  a43=(a04?a02:0);
  a44=arg[0]? arg[0][9] : 0;
  a43=(a43+a44);
  a45=(a17*a43);
  a25=(a14-a25);
  a46=(a11*a25);
  a47=(a04?a46:0);
  a47=(a45+a47);
  a48=(a42*a47);
  a40=(a40+a48);
  a40=(a04?a40:0);
  a48=(a17*a38);
  a49=(a30*a48);
  a47=(a49+a47);
  a39=(a11*a39);
  a39=(a04?a39:0);
  a47=(a47+a39);
  a47=(a17*a47);
  a40=(a40-a47);
  a46=(-a46);
  a46=(a04?a46:0);
  a46=(a46-a45);
  a43=(a11*a43);
  a43=(a04?a43:0);
  a25=(a17*a25);
  a43=(a43-a25);
  a43=(a30*a43);
  a46=(a46+a43);
  a46=(a17*a46);
  a40=(a40-a46);
  a46=(a15/a40);
  if (res[0]!=0) res[0][0]=a46;
  a36=(a30*a36);
  a46=(a11*a36);
  a43=(a28*a41);
  a46=(a46+a43);
  a43=arg[0]? arg[0][10] : 0;
  a43=(a43*a42);
  a46=(a46-a43);
  a46=(a04?a46:0);
  a43=(a46/a40);
  if (res[0]!=0) res[0][1]=a43;
  a35=(a04?a35:0);
  a35=(a04?a35:0);
  a20=(a20+a35);
  a32=(-a32);
  a32=(a04?a32:0);
  a32=(a04?a32:0);
  a20=(a20+a32);
  a20=(a20-a34);
  a34=(a38*a12);
  a34=(a04?a34:0);
  a34=(a04?a34:0);
  a20=(a20+a34);
  a38=(a38*a18);
  a20=(a20+a38);
  a38=(a28*a20);
  a18=(a38/a40);
  a18=(-a18);
  if (res[0]!=0) res[0][2]=a18;
  a00=(a00*a49);
  a36=(a17*a36);
  a00=(a00-a36);
  a28=(a28*a48);
  a00=(a00-a28);
  a28=(a00/a40);
  a28=(-a28);
  if (res[0]!=0) res[0][3]=a28;
  a28=(a37-a33);
  a36=(a28/a40);
  if (res[1]!=0) res[1][0]=a36;
  a42=(a41-a42);
  a42=(a04?a42:0);
  a36=(a42/a40);
  if (res[1]!=0) res[1][1]=a36;
  a36=(a20/a40);
  a36=(-a36);
  if (res[1]!=0) res[1][2]=a36;
  a36=(a17*a30);
  a36=(a36-a48);
  a49=(a36/a40);
  a49=(-a49);
  if (res[1]!=0) res[1][3]=a49;
  a12=(a11*a12);
  a12=(a01*a12);
  a49=(a10*a12);
  a49=(a04?a49:0);
  a18=(a13*a44);
  a49=(a49+a18);
  a49=(a04?a49:0);
  a18=(a19*a02);
  a49=(a49+a18);
  a49=(a04?a49:0);
  a18=(a19*a44);
  a49=(a49+a18);
  a12=(a12*a24);
  a12=(-a12);
  a12=(a04?a12:0);
  a12=(a04?a12:0);
  a12=(a04?a12:0);
  a49=(a49+a12);
  a02=(a02*a27);
  a02=(-a02);
  a02=(a04?a02:0);
  a49=(a49+a02);
  a02=(a44*a26);
  a02=(-a02);
  a02=(a04?a02:0);
  a02=(a04?a02:0);
  a49=(a49+a02);
  a02=(a44*a27);
  a49=(a49-a02);
  a02=arg[0]? arg[0][11] : 0;
  a37=(a37*a02);
  a37=(a49-a37);
  a12=(a37/a40);
  if (res[1]!=0) res[1][4]=a12;
  a02=(a30*a02);
  a12=(a11*a02);
  a12=(a04?a12:0);
  a18=(a10*a48);
  a34=(a11*a44);
  a32=(a10*a34);
  a32=(a04?a32:0);
  a18=(a18+a32);
  a13=(a13*a01);
  a13=(a04?a13:0);
  a13=(a04?a13:0);
  a18=(a18+a13);
  a19=(a19*a01);
  a18=(a18+a19);
  a19=(a17*a14);
  a13=(a19*a24);
  a18=(a18+a13);
  a19=(a10*a19);
  a18=(a18-a19);
  a19=(a48*a24);
  a18=(a18-a19);
  a34=(a34*a24);
  a34=(-a34);
  a34=(a04?a34:0);
  a18=(a18+a34);
  a26=(a26*a01);
  a26=(-a26);
  a26=(a04?a26:0);
  a26=(a04?a26:0);
  a18=(a18+a26);
  a27=(a27*a01);
  a18=(a18-a27);
  a12=(a12-a18);
  a27=(a12/a40);
  if (res[1]!=0) res[1][5]=a27;
  a27=0.;
  if (res[1]!=0) res[1][6]=a27;
  a26=(a10*a41);
  a14=(a11*a14);
  a34=(a14*a24);
  a26=(a26+a34);
  a26=(a04?a26:0);
  a44=(a17*a44);
  a34=(a44*a24);
  a26=(a26+a34);
  a14=(a10*a14);
  a14=(-a14);
  a14=(a04?a14:0);
  a26=(a26+a14);
  a44=(a10*a44);
  a26=(a26-a44);
  a44=(a41*a24);
  a44=(-a44);
  a44=(a04?a44:0);
  a26=(a26+a44);
  a02=(a17*a02);
  a02=(a26+a02);
  a44=(a02/a40);
  if (res[1]!=0) res[1][7]=a44;
  if (res[1]!=0) res[1][8]=a27;
  if (res[1]!=0) res[1][9]=a27;
  if (res[1]!=0) res[1][10]=a27;
  if (res[1]!=0) res[1][11]=a27;
  a09=(-a09);
  a44=sin(a09);
  a44=(a05*a44);
  a44=(a01+a44);
  a21=(-a21);
  a14=sin(a21);
  a14=(a23*a14);
  a44=(a44-a14);
  a33=(a33*a44);
  a49=(a49-a33);
  a33=(a49/a40);
  if (res[1]!=0) res[1][12]=a33;
  a41=(a41*a44);
  a41=(a04?a41:0);
  a41=(a41-a18);
  a18=(a41/a40);
  if (res[1]!=0) res[1][13]=a18;
  a18=(a20*a44);
  a33=(a18/a40);
  a33=(-a33);
  if (res[1]!=0) res[1][14]=a33;
  a48=(a48*a44);
  a26=(a26+a48);
  a48=(a26/a40);
  if (res[1]!=0) res[1][15]=a48;
  a48=arg[0]? arg[0][16] : 0;
  a33=arg[5]? arg[5][0] : 0;
  a14=arg[0]? arg[0][15] : 0;
  a34=arg[0]? arg[0][12] : 0;
  a06=(a08-a06);
  a34=(a34-a06);
  a19=arg[0]? arg[0][13] : 0;
  a34=(a34-a19);
  a19=arg[0]? arg[0][14] : 0;
  a19=(a34-a19);
  a13=arg[3]? arg[3][0] : 0;
  a19=(a19*a13);
  a14=(a14?a19:0);
  a33=(a33+a14);
  a14=casadi_fmax(a27,a33);
  a48=(a48?a14:0);
  a14=arg[0]? arg[0][17] : 0;
  a14=(a14?a33:0);
  a48=(a48+a14);
  if (res[2]!=0) res[2][0]=a48;
  a14=-1.5707963267948966e+00;
  a03=(a03?a14:0);
  a11=acos(a11);
  a11=(-a11);
  a04=(a04?a11:0);
  a03=(a03+a04);
  a04=(-a03);
  if (res[3]!=0) res[3][0]=a04;
  a11=arg[0]? arg[0][18] : 0;
  if (res[4]!=0) res[4][0]=a11;
  a11=arg[0]? arg[0][19] : 0;
  if (res[4]!=0) res[4][1]=a11;
  if (res[4]!=0) res[4][2]=a09;
  if (res[4]!=0) res[4][3]=a21;
  if (res[5]!=0) res[5][0]=a34;
  if (res[6]!=0) res[6][0]=a27;
  if (res[6]!=0) res[6][1]=a01;
  a34=arg[0]? arg[0][20] : 0;
  if (res[6]!=0) res[6][2]=a34;
  a21=arg[0]? arg[0][21] : 0;
  if (res[6]!=0) res[6][3]=a21;
  a21=arg[0]? arg[0][23] : 0;
  a09=arg[0]? arg[0][22] : 0;
  a11=(a09-a08);
  a14=cos(a11);
  a14=(a23*a14);
  a14=(a21-a14);
  a33=cos(a06);
  a33=(a05*a33);
  a33=(a14+a33);
  if (res[6]!=0) res[6][4]=a33;
  a19=arg[0]? arg[0][24] : 0;
  a11=sin(a11);
  a11=(a23*a11);
  a11=(a19+a11);
  a06=sin(a06);
  a05=(a05*a06);
  a05=(a11+a05);
  if (res[6]!=0) res[6][5]=a05;
  if (res[6]!=0) res[6][6]=a14;
  if (res[6]!=0) res[6][7]=a11;
  if (res[6]!=0) res[6][8]=a21;
  if (res[6]!=0) res[6][9]=a19;
  a19=arg[0]? arg[0][25] : 0;
  if (res[7]!=0) res[7][0]=a19;
  a08=(a08+a09);
  a08=(-a08);
  if (res[7]!=0) res[7][1]=a08;
  if (res[8]!=0) res[8][0]=a27;
  if (res[8]!=0) res[8][1]=a16;
  a08=arg[0]? arg[0][26] : 0;
  if (res[8]!=0) res[8][2]=a08;
  if (res[8]!=0) res[8][3]=a27;
  a04=sin(a04);
  a08=(-a04);
  if (res[8]!=0) res[8][4]=a08;
  a03=cos(a03);
  if (res[8]!=0) res[8][5]=a03;
  a08=(a01*a03);
  a09=arg[0]? arg[0][27] : 0;
  a08=(a08+a09);
  a09=(a08*a04);
  a19=arg[0]? arg[0][28] : 0;
  a21=(a01*a04);
  a19=(a19-a21);
  a21=(a19*a03);
  a09=(a09+a21);
  a09=(-a09);
  if (res[8]!=0) res[8][6]=a09;
  if (res[8]!=0) res[8][7]=a27;
  if (res[8]!=0) res[8][8]=a27;
  if (res[8]!=0) res[8][9]=a16;
  if (res[8]!=0) res[8][10]=a27;
  a24=(a24-a10);
  if (res[8]!=0) res[8][11]=a24;
  if (res[8]!=0) res[8][12]=a16;
  if (res[8]!=0) res[8][13]=a27;
  a24=arg[0]? arg[0][29] : 0;
  if (res[8]!=0) res[8][14]=a24;
  if (res[8]!=0) res[8][15]=a27;
  if (res[8]!=0) res[8][16]=a03;
  if (res[8]!=0) res[8][17]=a04;
  a19=(a19*a04);
  a08=(a08*a03);
  a19=(a19-a08);
  a19=(-a19);
  if (res[8]!=0) res[8][18]=a19;
  if (res[8]!=0) res[8][19]=a27;
  if (res[8]!=0) res[8][20]=a16;
  if (res[8]!=0) res[8][21]=a27;
  if (res[8]!=0) res[8][22]=a27;
  if (res[8]!=0) res[8][23]=a44;
  if (res[9]!=0) res[9][0]=a27;
  a44=arg[0]? arg[0][30] : 0;
  if (res[9]!=0) res[9][1]=a44;
  a44=arg[0]? arg[0][31] : 0;
  a44=(a48-a44);
  a19=arg[0]? arg[0][32] : 0;
  a44=(a44-a19);
  if (res[9]!=0) res[9][2]=a44;
  a22=(a22*a29);
  a22=(a22*a23);
  a23=arg[0]? arg[0][33] : 0;
  a48=(a48+a23);
  a31=(a31*a30);
  a48=(a48+a31);
  a22=(a22-a48);
  if (res[9]!=0) res[9][3]=a22;
  if (res[10]!=0) res[10][0]=a27;
  a22=(-a07);
  if (res[10]!=0) res[10][1]=a22;
  a34=(a34-a33);
  a17=casadi_fabs(a17);
  a01=(a01*a17);
  a34=(a34+a01);
  a34=(-a34);
  if (res[11]!=0) res[11][0]=a34;
  if (res[11]!=0) res[11][1]=a16;
  a07=casadi_fabs(a07);
  a07=(a07<=a16);
  a07=(!a07);
  a01=2.;
  a07=(a07?a01:0);
  a01=64.;
  a34=(a27<=a34);
  a34=(a34?a16:0);
  a34=(a16-a34);
  a01=(a01*a34);
  a07=(a07+a01);
  a01=128.;
  a27=(a40!=a27);
  a40=casadi_fabs(a40);
  a34=casadi_inf;
  a40=(a40<a34);
  a26=casadi_fabs(a26);
  a26=(a26<a34);
  a18=casadi_fabs(a18);
  a18=(a18<a34);
  a41=casadi_fabs(a41);
  a41=(a41<a34);
  a49=casadi_fabs(a49);
  a49=(a49<a34);
  a02=casadi_fabs(a02);
  a02=(a02<a34);
  a12=casadi_fabs(a12);
  a12=(a12<a34);
  a37=casadi_fabs(a37);
  a37=(a37<a34);
  a36=casadi_fabs(a36);
  a36=(a36<a34);
  a20=casadi_fabs(a20);
  a20=(a20<a34);
  a42=casadi_fabs(a42);
  a42=(a42<a34);
  a28=casadi_fabs(a28);
  a28=(a28<a34);
  a00=casadi_fabs(a00);
  a00=(a00<a34);
  a38=casadi_fabs(a38);
  a38=(a38<a34);
  a46=casadi_fabs(a46);
  a46=(a46<a34);
  a15=casadi_fabs(a15);
  a15=(a15<a34);
  a15=(a15?a16:0);
  a46=(a46?a15:0);
  a38=(a38?a46:0);
  a00=(a00?a38:0);
  a28=(a28?a00:0);
  a42=(a42?a28:0);
  a20=(a20?a42:0);
  a36=(a36?a20:0);
  a37=(a37?a36:0);
  a12=(a12?a37:0);
  a02=(a02?a12:0);
  a49=(a49?a02:0);
  a41=(a41?a49:0);
  a18=(a18?a41:0);
  a26=(a26?a18:0);
  a40=(a40?a26:0);
  a27=(a27?a40:0);
  a16=(a16-a27);
  a01=(a01*a16);
  a07=(a07+a01);
  a01=arg[0]? arg[0][34] : 0;
  a07=(a07+a01);
  if (res[12]!=0) res[12][0]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f92(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s65;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_B_rocker_forward:(c[35x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f93(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f92(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=35;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f93(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_B_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s66;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 50;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 50*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_B_rocker_forward:(c[35x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f94(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f92(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=35;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f94(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_B_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s67;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 50;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 50*sizeof(casadi_real);
  return 0;
}

/* step_phase_B_rocker_forward_consts:(geom[7],loads[3],spring[2])->(c[35]) */
static int casadi_f95(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[0]? arg[0][6] : 0;
  a09=cos(a08);
  a09=(a07*a09);
  a09=(a06-a09);
  a10=casadi_sq(a09);
  a11=sin(a08);
  a12=casadi_sq(a11);
  a13=casadi_sq(a07);
  a12=(a12*a13);
  a10=(a10+a12);
  a10=sqrt(a10);
  if (res[0]!=0) res[0][1]=a10;
  a11=(a11*a07);
  a11=atan2(a11,a09);
  if (res[0]!=0) res[0][2]=a11;
  a09=(a01-a02);
  a10=cos(a09);
  a10=(a00*a10);
  if (res[0]!=0) res[0][3]=a10;
  a12=arg[0]? arg[0][4] : 0;
  a13=casadi_sq(a12);
  if (res[0]!=0) res[0][4]=a13;
  a13=arg[1]? arg[1][0] : 0;
  a14=3.;
  a15=arg[1]? arg[1][1] : 0;
  a16=(a14*a15);
  a16=(a13+a16);
  if (res[0]!=0) res[0][5]=a16;
  a17=arg[1]? arg[1][2] : 0;
  a18=(a13*a17);
  if (res[0]!=0) res[0][6]=a18;
  a18=cos(a02);
  a18=(a03*a18);
  a19=(a18*a15);
  a10=(a10*a15);
  a19=(a19+a10);
  if (res[0]!=0) res[0][7]=a19;
  if (res[0]!=0) res[0][8]=a18;
  a09=sin(a09);
  a09=(a00*a09);
  if (res[0]!=0) res[0][9]=a09;
  a18=(a18*a16);
  if (res[0]!=0) res[0][10]=a18;
  a18=(-a02);
  a16=sin(a18);
  a16=(a03*a16);
  a16=(a12+a16);
  if (res[0]!=0) res[0][11]=a16;
  a16=-3.1415926535897931e+00;
  a09=(a08+a16);
  if (res[0]!=0) res[0][12]=a09;
  if (res[0]!=0) res[0][13]=a02;
  a16=(a08+a16);
  a09=sin(a01);
  a09=(a09*a00);
  a09=(-a09);
  a19=cos(a01);
  a19=(a00*a19);
  a19=(a03-a19);
  a09=atan2(a09,a19);
  a19=(a09-a01);
  a19=sin(a19);
  a19=(a00*a19);
  a10=cos(a08);
  a10=(a07*a10);
  a06=(a06-a10);
  a10=casadi_sq(a06);
  a20=sin(a08);
  a21=casadi_sq(a20);
  a22=casadi_sq(a07);
  a21=(a21*a22);
  a10=(a10+a21);
  a10=sqrt(a10);
  a19=(a19/a10);
  a19=asin(a19);
  a20=(a20*a07);
  a20=atan2(a20,a06);
  a19=(a19-a20);
  a16=(a16-a19);
  a16=(a16-a09);
  if (res[0]!=0) res[0][14]=a16;
  a09=arg[2]? arg[2][0] : 0;
  a19=0.;
  a20=(a09==a19);
  a20=(!a20);
  if (res[0]!=0) res[0][15]=a20;
  a20=arg[2]? arg[2][1] : 0;
  a20=(a19<a20);
  if (res[0]!=0) res[0][16]=a20;
  a20=(!a20);
  if (res[0]!=0) res[0][17]=a20;
  if (res[0]!=0) res[0][18]=a18;
  a20=(-a04);
  if (res[0]!=0) res[0][19]=a20;
  a20=cos(a02);
  a20=(a03*a20);
  a04=cos(a04);
  a04=(a00*a04);
  a04=(a20-a04);
  if (res[0]!=0) res[0][20]=a04;
  a04=sin(a02);
  a04=(a03*a04);
  a04=(a12-a04);
  a05=(a05+a04);
  if (res[0]!=0) res[0][21]=a05;
  a11=(a11+a08);
  if (res[0]!=0) res[0][22]=a11;
  if (res[0]!=0) res[0][23]=a20;
  if (res[0]!=0) res[0][24]=a04;
  a04=3.1415926535897931e+00;
  a04=(a04-a02);
  if (res[0]!=0) res[0][25]=a04;
  a04=cos(a02);
  a04=(a03*a04);
  a20=(-a04);
  if (res[0]!=0) res[0][26]=a20;
  a01=(a01-a02);
  a02=sin(a01);
  a02=(a00*a02);
  if (res[0]!=0) res[0][27]=a02;
  a01=cos(a01);
  a00=(a00*a01);
  if (res[0]!=0) res[0][28]=a00;
  a18=sin(a18);
  a03=(a03*a18);
  a12=(a12+a03);
  if (res[0]!=0) res[0][29]=a12;
  a14=(a14*a15);
  a14=(a13+a14);
  if (res[0]!=0) res[0][30]=a14;
  a00=(a00*a15);
  if (res[0]!=0) res[0][31]=a00;
  a04=(a04*a15);
  if (res[0]!=0) res[0][32]=a04;
  a13=(a13*a17);
  if (res[0]!=0) res[0][33]=a13;
  a13=256.;
  a17=1.;
  a09=(a09==a19);
  a19=(a09?a17:0);
  a09=(!a09);
  a16=casadi_fabs(a16);
  a04=casadi_inf;
  a16=(a16<a04);
  a16=(a16?a17:0);
  a09=(a09?a16:0);
  a19=(a19+a09);
  a17=(a17-a19);
  a13=(a13*a17);
  if (res[0]!=0) res[0][34]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f95(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_B_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_B_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_B_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_B_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_B_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s65;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_B_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f96(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55;
  a00=arg[7]? arg[7][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[5]? arg[5][0] : 0;
  a01=(a01+a02);
  a03=arg[0]? arg[0][1] : 0;
  a01=(a01/a03);
  a03=casadi_fabs(a01);
  a04=1.;
  a03=(a03<=a04);
  a03=(!a03);
  a05=2.;
  a03=(a03?a05:0);
  a05=64.;
  a06=0.;
  a07=arg[0]? arg[0][5] : 0;
  a08=arg[0]? arg[0][3] : 0;
  a09=arg[1]? arg[1][3] : 0;
  a10=arg[0]? arg[0][2] : 0;
  a01=asin(a01);
  a10=(a10-a01);
  a10=cos(a10);
  a10=(a09*a10);
  a08=(a08-a10);
  a10=arg[1]? arg[1][2] : 0;
  a11=arg[0]? arg[0][4] : 0;
  a12=(a01-a11);
  a13=cos(a12);
  a13=(a10*a13);
  a08=(a08+a13);
  a07=(a07-a08);
  a08=arg[1]? arg[1][4] : 0;
  a13=(a08<=a02);
  a14=(a13?a04:0);
  a13=(!a13);
  a02=(a08-a02);
  a15=casadi_sq(a02);
  a16=arg[0]? arg[0][6] : 0;
  a15=(a15/a16);
  a15=(a04-a15);
  a15=sqrt(a15);
  a15=(a13?a15:0);
  a14=(a14+a15);
  a15=casadi_fabs(a14);
  a15=(a08*a15);
  a07=(a07+a15);
  a07=(-a07);
  a07=(a06<=a07);
  a07=(a07?a04:0);
  a07=(a04-a07);
  a05=(a05*a07);
  a03=(a03+a05);
  a05=128.;
  a07=(a02/a08);
  a15=arg[0]? arg[0][7] : 0;
  a16=(-a07);
  a16=(a13?a16:0);
  a16=(a15+a16);
  a17=(a14*a16);
  a11=(a11-a01);
  a01=-3.1415926535897931e+00;
  a11=(a11+a01);
  a01=cos(a11);
  a01=(a10*a01);
  a18=arg[1]? arg[1][6] : 0;
  a18=(a11+a18);
  a19=cos(a18);
  a19=(a19*a09);
  a20=(a01-a19);
  a21=(a07*a15);
  a22=(a20*a21);
  a22=(-a22);
  a22=(a13?a22:0);
  a17=(a17+a22);
  a17=(a07*a17);
  a22=(a07*a20);
  a23=(a13?a02:0);
  a24=arg[0]? arg[0][8] : 0;
  a23=(a23+a24);
  a25=(a14*a23);
  a26=arg[0]? arg[0][9] : 0;
  a27=(a14*a08);
  a28=(a26-a27);
  a29=(a07*a28);
  a30=(a13?a29:0);
  a30=(a25+a30);
  a31=(a22*a30);
  a17=(a17+a31);
  a17=(a13?a17:0);
  a31=(a14*a15);
  a32=(a20*a31);
  a30=(a32+a30);
  a16=(a07*a16);
  a16=(a13?a16:0);
  a30=(a30+a16);
  a30=(a14*a30);
  a17=(a17-a30);
  a29=(-a29);
  a29=(a13?a29:0);
  a29=(a29-a25);
  a23=(a07*a23);
  a23=(a13?a23:0);
  a28=(a14*a28);
  a23=(a23-a28);
  a23=(a20*a23);
  a29=(a29+a23);
  a29=(a14*a29);
  a17=(a17-a29);
  a29=(a17!=a06);
  a23=casadi_fabs(a17);
  a28=casadi_inf;
  a23=(a23<a28);
  a25=(a01*a21);
  a30=(a07*a26);
  a16=(a30*a19);
  a25=(a25+a16);
  a25=(a13?a25:0);
  a16=(a14*a24);
  a33=(a16*a19);
  a25=(a25+a33);
  a30=(a01*a30);
  a30=(-a30);
  a30=(a13?a30:0);
  a25=(a25+a30);
  a16=(a01*a16);
  a25=(a25-a16);
  a16=(a21*a19);
  a16=(-a16);
  a16=(a13?a16:0);
  a25=(a25+a16);
  a11=(-a11);
  a11=sin(a11);
  a10=(a10*a11);
  a10=(a08+a10);
  a18=(-a18);
  a18=sin(a18);
  a09=(a09*a18);
  a10=(a10-a09);
  a09=(a31*a10);
  a09=(a25+a09);
  a18=casadi_fabs(a09);
  a18=(a18<a28);
  a11=casadi_sq(a14);
  a16=(a14*a11);
  a16=(a08*a16);
  a30=casadi_sq(a07);
  a33=(a27*a30);
  a34=(a13?a33:0);
  a34=(a13?a34:0);
  a34=(a16+a34);
  a35=(a26*a30);
  a36=(-a35);
  a36=(a13?a36:0);
  a36=(a13?a36:0);
  a34=(a34+a36);
  a36=(a26*a11);
  a34=(a34-a36);
  a37=(a15*a30);
  a37=(a13?a37:0);
  a37=(a13?a37:0);
  a34=(a34+a37);
  a15=(a15*a11);
  a34=(a34+a15);
  a15=(a34*a10);
  a37=casadi_fabs(a15);
  a37=(a37<a28);
  a38=(a21*a10);
  a38=(a13?a38:0);
  a39=(a01*a31);
  a40=(a07*a24);
  a41=(a01*a40);
  a41=(a13?a41:0);
  a39=(a39+a41);
  a41=(a01*a30);
  a42=(a41*a08);
  a42=(a13?a42:0);
  a42=(a13?a42:0);
  a39=(a39+a42);
  a42=(a01*a11);
  a43=(a42*a08);
  a39=(a39+a43);
  a43=(a14*a26);
  a44=(a43*a19);
  a39=(a39+a44);
  a43=(a01*a43);
  a39=(a39-a43);
  a43=(a31*a19);
  a39=(a39-a43);
  a40=(a40*a19);
  a40=(-a40);
  a40=(a13?a40:0);
  a39=(a39+a40);
  a40=(a30*a19);
  a43=(a40*a08);
  a43=(-a43);
  a43=(a13?a43:0);
  a43=(a13?a43:0);
  a39=(a39+a43);
  a11=(a19*a11);
  a43=(a11*a08);
  a39=(a39-a43);
  a38=(a38-a39);
  a43=casadi_fabs(a38);
  a43=(a43<a28);
  a30=(a07*a30);
  a08=(a08*a30);
  a30=(a01*a08);
  a30=(a13?a30:0);
  a44=(a41*a24);
  a30=(a30+a44);
  a30=(a13?a30:0);
  a44=(a42*a02);
  a30=(a30+a44);
  a30=(a13?a30:0);
  a44=(a42*a24);
  a30=(a30+a44);
  a08=(a08*a19);
  a08=(-a08);
  a08=(a13?a08:0);
  a08=(a13?a08:0);
  a08=(a13?a08:0);
  a30=(a30+a08);
  a02=(a02*a11);
  a02=(-a02);
  a02=(a13?a02:0);
  a30=(a30+a02);
  a02=(a24*a40);
  a02=(-a02);
  a02=(a13?a02:0);
  a02=(a13?a02:0);
  a30=(a30+a02);
  a24=(a24*a11);
  a30=(a30-a24);
  a35=(a13?a35:0);
  a35=(a13?a35:0);
  a35=(a35+a36);
  a35=(a35-a16);
  a33=(-a33);
  a33=(a13?a33:0);
  a33=(a13?a33:0);
  a35=(a35+a33);
  a10=(a35*a10);
  a10=(a30-a10);
  a33=casadi_fabs(a10);
  a33=(a33<a28);
  a36=arg[0]? arg[0][10] : 0;
  a24=(a20*a36);
  a02=(a14*a24);
  a25=(a25+a02);
  a02=casadi_fabs(a25);
  a02=(a02<a28);
  a24=(a07*a24);
  a24=(a13?a24:0);
  a24=(a24-a39);
  a39=casadi_fabs(a24);
  a39=(a39<a28);
  a08=(a13?a41:0);
  a08=(a13?a08:0);
  a08=(a08+a42);
  a44=(-a40);
  a44=(a13?a44:0);
  a44=(a13?a44:0);
  a08=(a08+a44);
  a08=(a08-a11);
  a36=(a08*a36);
  a30=(a30-a36);
  a36=casadi_fabs(a30);
  a36=(a36<a28);
  a44=(a14*a20);
  a44=(a44-a31);
  a45=casadi_fabs(a44);
  a45=(a45<a28);
  a46=casadi_fabs(a34);
  a46=(a46<a28);
  a47=(a21-a22);
  a48=(a13?a47:0);
  a48=casadi_fabs(a48);
  a48=(a48<a28);
  a49=(a08-a35);
  a50=casadi_fabs(a49);
  a50=(a50<a28);
  a51=arg[0]? arg[0][11] : 0;
  a32=(a51*a32);
  a52=arg[0]? arg[0][12] : 0;
  a53=(a20*a52);
  a54=(a14*a53);
  a32=(a32-a54);
  a54=arg[0]? arg[0][13] : 0;
  a55=arg[2]? arg[2][0] : 0;
  a55=(a19*a55);
  a54=(a54-a55);
  a55=arg[2]? arg[2][1] : 0;
  a20=(a20*a55);
  a54=(a54+a20);
  a31=(a54*a31);
  a32=(a32-a31);
  a31=casadi_fabs(a32);
  a31=(a31<a28);
  a20=(a54*a34);
  a55=casadi_fabs(a20);
  a55=(a55<a28);
  a53=(a07*a53);
  a21=(a54*a21);
  a53=(a53+a21);
  a21=arg[0]? arg[0][14] : 0;
  a21=(a21*a22);
  a53=(a53-a21);
  a53=(a13?a53:0);
  a21=casadi_fabs(a53);
  a21=(a21<a28);
  a22=(a41*a26);
  a22=(a13?a22:0);
  a22=(a13?a22:0);
  a42=(a42*a26);
  a22=(a22+a42);
  a19=(a16*a19);
  a22=(a22+a19);
  a19=(a27*a40);
  a19=(a13?a19:0);
  a19=(a13?a19:0);
  a22=(a22+a19);
  a01=(a01*a16);
  a22=(a22-a01);
  a41=(a41*a27);
  a41=(-a41);
  a41=(a13?a41:0);
  a41=(a13?a41:0);
  a22=(a22+a41);
  a40=(a26*a40);
  a40=(-a40);
  a40=(a13?a40:0);
  a40=(a13?a40:0);
  a22=(a22+a40);
  a26=(a26*a11);
  a22=(a22-a26);
  a51=(a51*a22);
  a54=(a54*a35);
  a51=(a51-a54);
  a52=(a52*a08);
  a51=(a51-a52);
  a52=casadi_fabs(a51);
  a52=(a52<a28);
  a52=(a52?a04:0);
  a21=(a21?a52:0);
  a55=(a55?a21:0);
  a31=(a31?a55:0);
  a50=(a50?a31:0);
  a48=(a48?a50:0);
  a46=(a46?a48:0);
  a45=(a45?a46:0);
  a36=(a36?a45:0);
  a39=(a39?a36:0);
  a02=(a02?a39:0);
  a33=(a33?a02:0);
  a43=(a43?a33:0);
  a37=(a37?a43:0);
  a18=(a18?a37:0);
  a23=(a23?a18:0);
  a29=(a29?a23:0);
  a04=(a04-a29);
  a05=(a05*a04);
  a03=(a03+a05);
  a05=arg[0]? arg[0][15] : 0;
  a03=(a03+a05);
  a05=(a03==a06);
  a05=(!a05);
  a04=casadi_nan;
  a05=(a05?a04:0);
  a04=(a00+a05);
  if (res[0]!=0) res[0][0]=a04;
  a25=(a25*a00);
  a29=arg[0]? arg[0][20] : 0;
  a23=arg[6]? arg[6][0] : 0;
  a18=arg[0]? arg[0][19] : 0;
  a37=arg[0]? arg[0][16] : 0;
  a37=(a37-a12);
  a12=arg[0]? arg[0][17] : 0;
  a37=(a37-a12);
  a12=arg[0]? arg[0][18] : 0;
  a37=(a37-a12);
  a12=arg[3]? arg[3][0] : 0;
  a37=(a37*a12);
  a18=(a18?a37:0);
  a23=(a23+a18);
  a18=casadi_fmax(a06,a23);
  a29=(a29?a18:0);
  a18=arg[0]? arg[0][21] : 0;
  a18=(a18?a23:0);
  a29=(a29+a18);
  a44=(a44*a29);
  a25=(a25-a44);
  a44=arg[7]? arg[7][2] : 0;
  a09=(a09*a44);
  a25=(a25+a09);
  a25=(a25-a32);
  a25=(a25/a17);
  a25=(a25+a05);
  if (res[0]!=0) res[0][1]=a25;
  a32=(a44+a05);
  if (res[0]!=0) res[0][2]=a32;
  a49=(a49*a29);
  a30=(a30*a00);
  a49=(a49+a30);
  a10=(a10*a44);
  a49=(a49+a10);
  a51=(a51+a49);
  a51=(a51/a17);
  a51=(a51+a05);
  if (res[1]!=0) res[1][0]=a51;
  a47=(a47*a29);
  a47=(a13?a47:0);
  a24=(a24*a00);
  a47=(a47+a24);
  a38=(a38*a44);
  a47=(a47+a38);
  a53=(a53+a47);
  a53=(a53/a17);
  a53=(a53+a05);
  a47=(a07*a53);
  a47=(a13?a47:0);
  a38=(a14*a25);
  a47=(a47+a38);
  if (res[1]!=0) res[1][1]=a47;
  a34=(a34*a29);
  a15=(a15*a44);
  a34=(a34+a15);
  a20=(a20+a34);
  a20=(a20/a17);
  a20=(a05-a20);
  if (res[1]!=0) res[1][2]=a20;
  a07=(a07*a25);
  a13=(a13?a07:0);
  a14=(a53*a14);
  a13=(a13-a14);
  a13=(-a13);
  if (res[2]!=0) res[2][0]=a13;
  if (res[3]!=0) res[3][0]=a29;
  a29=(a51<=a06);
  a29=(!a29);
  a13=arg[4]? arg[4][0] : 0;
  a14=arg[8]? arg[8][0] : 0;
  a07=(a51*a14);
  a07=(a13+a07);
  a29=(a29?a07:0);
  a04=casadi_fabs(a04);
  a29=(a29-a04);
  if (res[4]!=0) res[4][0]=a29;
  if (res[4]!=0) res[4][1]=a51;
  a04=(a53*a14);
  a25=casadi_fabs(a25);
  a04=(a04-a25);
  if (res[4]!=0) res[4][2]=a04;
  if (res[4]!=0) res[4][3]=a53;
  a06=(a20<=a06);
  a06=(!a06);
  a14=(a20*a14);
  a13=(a13+a14);
  a06=(a06?a13:0);
  a32=casadi_fabs(a32);
  a06=(a06-a32);
  if (res[4]!=0) res[4][4]=a06;
  if (res[4]!=0) res[4][5]=a20;
  a29=casadi_fmin(a29,a51);
  a29=casadi_fmin(a29,a04);
  a29=casadi_fmin(a29,a53);
  a29=casadi_fmin(a29,a06);
  a29=casadi_fmin(a29,a20);
  a29=(a29+a05);
  if (res[5]!=0) res[5][0]=a29;
  if (res[6]!=0) res[6][0]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f96(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_B_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f97(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f97(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_B_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 56;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 56*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_B_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f98(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f96(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f98(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_B_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_B_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_B_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_B_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_B_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 56;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_B_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 56*sizeof(casadi_real);
  return 0;
}

/* step_contact_B_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[22]) */
static int casadi_f99(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[0]? arg[0][5] : 0;
  a02=sin(a01);
  a02=(a02*a00);
  a02=(-a02);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a01);
  a04=(a00*a04);
  a04=(a03-a04);
  a02=atan2(a02,a04);
  a04=(a02-a01);
  a05=sin(a04);
  a05=(a00*a05);
  if (res[0]!=0) res[0][0]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=arg[0]? arg[0][6] : 0;
  a08=cos(a07);
  a08=(a06*a08);
  a08=(a05-a08);
  a09=casadi_sq(a08);
  a10=sin(a07);
  a11=casadi_sq(a10);
  a12=casadi_sq(a06);
  a11=(a11*a12);
  a09=(a09+a11);
  a09=sqrt(a09);
  if (res[0]!=0) res[0][1]=a09;
  a10=(a10*a06);
  a10=atan2(a10,a08);
  a08=(a10+a07);
  if (res[0]!=0) res[0][2]=a08;
  a08=cos(a02);
  a08=(a03*a08);
  if (res[0]!=0) res[0][3]=a08;
  if (res[0]!=0) res[0][4]=a10;
  a04=cos(a04);
  a04=(a00*a04);
  a08=(a08-a04);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][4] : 0;
  a04=casadi_sq(a08);
  if (res[0]!=0) res[0][6]=a04;
  a04=cos(a02);
  a04=(a03*a04);
  if (res[0]!=0) res[0][7]=a04;
  a10=(a01-a02);
  a09=sin(a10);
  a09=(a00*a09);
  if (res[0]!=0) res[0][8]=a09;
  a10=cos(a10);
  a10=(a00*a10);
  if (res[0]!=0) res[0][9]=a10;
  a09=(-a02);
  a09=sin(a09);
  a09=(a03*a09);
  a08=(a08+a09);
  if (res[0]!=0) res[0][10]=a08;
  a08=arg[1]? arg[1][0] : 0;
  a09=3.;
  a11=arg[1]? arg[1][1] : 0;
  a09=(a09*a11);
  a09=(a08+a09);
  if (res[0]!=0) res[0][11]=a09;
  a12=(a04*a11);
  a10=(a10*a11);
  a12=(a12+a10);
  if (res[0]!=0) res[0][12]=a12;
  a12=arg[1]? arg[1][2] : 0;
  a08=(a08*a12);
  if (res[0]!=0) res[0][13]=a08;
  a04=(a04*a09);
  if (res[0]!=0) res[0][14]=a04;
  a04=256.;
  a09=1.;
  a08=arg[2]? arg[2][0] : 0;
  a12=0.;
  a10=(a08==a12);
  a11=(a10?a09:0);
  a10=(!a10);
  a13=-3.1415926535897931e+00;
  a14=(a07+a13);
  a15=sin(a01);
  a15=(a15*a00);
  a15=(-a15);
  a16=cos(a01);
  a16=(a00*a16);
  a03=(a03-a16);
  a15=atan2(a15,a03);
  a01=(a15-a01);
  a01=sin(a01);
  a00=(a00*a01);
  a01=cos(a07);
  a01=(a06*a01);
  a05=(a05-a01);
  a01=casadi_sq(a05);
  a03=sin(a07);
  a16=casadi_sq(a03);
  a17=casadi_sq(a06);
  a16=(a16*a17);
  a01=(a01+a16);
  a01=sqrt(a01);
  a00=(a00/a01);
  a00=asin(a00);
  a03=(a03*a06);
  a03=atan2(a03,a05);
  a00=(a00-a03);
  a14=(a14-a00);
  a14=(a14-a15);
  a15=casadi_fabs(a14);
  a00=casadi_inf;
  a15=(a15<a00);
  a15=(a15?a09:0);
  a10=(a10?a15:0);
  a11=(a11+a10);
  a09=(a09-a11);
  a04=(a04*a09);
  if (res[0]!=0) res[0][15]=a04;
  a07=(a07+a13);
  if (res[0]!=0) res[0][16]=a07;
  if (res[0]!=0) res[0][17]=a02;
  if (res[0]!=0) res[0][18]=a14;
  a08=(a08==a12);
  a08=(!a08);
  if (res[0]!=0) res[0][19]=a08;
  a08=arg[2]? arg[2][1] : 0;
  a12=(a12<a08);
  if (res[0]!=0) res[0][20]=a12;
  a12=(!a12);
  if (res[0]!=0) res[0][21]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f99(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_B_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_B_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_B_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_B_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_B_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_B_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_rocker_forward:(c[16],geom[7],loads[3],spring[2],H,M_k0)->(q0[4],J[16],M_k,face_angle,theta[4],psi,points[10],theta_lower[2],M_eq[24],b_eq[4],s[2],edge_gap[2],status) */
static int casadi_f100(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=arg[1]? arg[1][4] : 0;
  a01=arg[4]? arg[4][0] : 0;
  a02=(a00<=a01);
  a03=(!a02);
  a04=(a00-a01);
  a05=(a04/a00);
  a06=arg[1]? arg[1][5] : 0;
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][0] : 0;
  a01=(a01/a08);
  a08=(-a01);
  a08=asin(a08);
  a09=(a07+a08);
  a10=(a06-a09);
  a11=cos(a10);
  a12=(a05*a11);
  a13=arg[0]? arg[0][2] : 0;
  a12=(a12*a13);
  a14=arg[1]? arg[1][2] : 0;
  a15=arg[0]? arg[0][4] : 0;
  a16=arg[1]? arg[1][1] : 0;
  a06=(a09-a06);
  a17=sin(a06);
  a17=(a16*a17);
  a18=arg[0]? arg[0][3] : 0;
  a18=(a17/a18);
  a19=asin(a18);
  a20=(a15-a19);
  a21=-3.1415926535897931e+00;
  a20=(a20+a21);
  a21=cos(a20);
  a21=(a14*a21);
  a22=arg[1]? arg[1][3] : 0;
  a23=arg[1]? arg[1][6] : 0;
  a23=(a20+a23);
  a24=cos(a23);
  a25=(a22*a24);
  a26=(a21-a25);
  a12=(a12*a26);
  a12=(a12*a16);
  a27=arg[1]? arg[1][0] : 0;
  a28=cos(a09);
  a28=(a27*a28);
  a29=arg[2]? arg[2][1] : 0;
  a30=(a28*a29);
  a31=(a11*a16);
  a32=(a31*a29);
  a32=(a30+a32);
  a33=(a26*a32);
  a34=(a05*a33);
  a35=(a05*a31);
  a36=arg[0]? arg[0][5] : 0;
  a37=arg[2]? arg[2][0] : 0;
  a38=(a25*a37);
  a36=(a36-a38);
  a38=(a26*a29);
  a36=(a36+a38);
  a38=(a35*a36);
  a34=(a34+a38);
  a12=(a12-a34);
  a12=(a03?a12:0);
  a34=(a05*a26);
  a38=1.;
  a39=(a02?a38:0);
  a40=casadi_sq(a04);
  a41=arg[0]? arg[0][6] : 0;
  a40=(a40/a41);
  a40=(a38-a40);
  a40=sqrt(a40);
  a40=(a03?a40:0);
  a39=(a39+a40);
  a40=(a39*a00);
  a41=(a28-a40);
  a42=(a05*a41);
  a42=(a03?a42:0);
  a43=(-a09);
  a44=sin(a43);
  a44=(a27*a44);
  a45=(a03?a04:0);
  a45=(a44+a45);
  a46=(a39*a45);
  a42=(a42+a46);
  a42=(a34*a42);
  a42=(-a42);
  a42=(a03?a42:0);
  a46=(a39*a26);
  a47=(a39*a31);
  a45=(a05*a45);
  a45=(a03?a45:0);
  a45=(a47+a45);
  a41=(a39*a41);
  a45=(a45-a41);
  a45=(a46*a45);
  a42=(a42+a45);
  a45=casadi_sq(a05);
  a41=(a11*a45);
  a41=(a41*a26);
  a41=(a41*a16);
  a41=(a03?a41:0);
  a41=(a03?a41:0);
  a42=(a42+a41);
  a41=(a12/a42);
  if (res[0]!=0) res[0][0]=a41;
  a41=(a45*a28);
  a48=(a03?a41:0);
  a48=(a03?a48:0);
  a49=casadi_sq(a39);
  a50=(a49*a28);
  a48=(a48+a50);
  a51=(a39*a49);
  a51=(a00*a51);
  a48=(a48-a51);
  a52=(a45*a40);
  a53=(-a52);
  a53=(a03?a53:0);
  a53=(a03?a53:0);
  a48=(a48+a53);
  a53=(a36*a48);
  a54=(a45*a21);
  a55=(a03?a54:0);
  a55=(a03?a55:0);
  a56=(a49*a21);
  a55=(a55+a56);
  a57=(a45*a25);
  a58=(-a57);
  a58=(a03?a58:0);
  a58=(a03?a58:0);
  a55=(a55+a58);
  a58=(a49*a25);
  a55=(a55-a58);
  a32=(a32*a55);
  a53=(a53+a32);
  a32=(a57*a40);
  a59=(a54*a28);
  a32=(a32+a59);
  a32=(a03?a32:0);
  a32=(a03?a32:0);
  a59=(a56*a28);
  a32=(a32+a59);
  a59=(a51*a25);
  a32=(a32+a59);
  a59=(a57*a28);
  a59=(-a59);
  a59=(a03?a59:0);
  a59=(a03?a59:0);
  a32=(a32+a59);
  a59=(a58*a28);
  a32=(a32-a59);
  a40=(a54*a40);
  a40=(-a40);
  a40=(a03?a40:0);
  a40=(a03?a40:0);
  a32=(a32+a40);
  a40=(a51*a21);
  a32=(a32-a40);
  a32=(a13*a32);
  a53=(a53-a32);
  a32=(a53/a42);
  if (res[0]!=0) res[0][1]=a32;
  a52=(a03?a52:0);
  a52=(a03?a52:0);
  a51=(a51+a52);
  a41=(-a41);
  a41=(a03?a41:0);
  a41=(a03?a41:0);
  a51=(a51+a41);
  a51=(a51-a50);
  a50=(a45*a31);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a51=(a51+a50);
  a49=(a49*a31);
  a51=(a51+a49);
  a49=(a36*a51);
  a31=(a49/a42);
  if (res[0]!=0) res[0][2]=a31;
  a33=(a39*a33);
  a36=(a47*a36);
  a33=(a33+a36);
  a13=(a13*a47);
  a13=(a13*a26);
  a33=(a33-a13);
  a13=(a33/a42);
  a13=(-a13);
  if (res[0]!=0) res[0][3]=a13;
  a34=(a35-a34);
  a34=(-a34);
  a34=(a03?a34:0);
  a13=(a34/a42);
  if (res[1]!=0) res[1][0]=a13;
  a13=(a48-a55);
  a36=(a13/a42);
  if (res[1]!=0) res[1][1]=a36;
  a36=(a51/a42);
  if (res[1]!=0) res[1][2]=a36;
  a46=(a47-a46);
  a36=(a46/a42);
  a36=(-a36);
  if (res[1]!=0) res[1][3]=a36;
  a36=0.;
  if (res[1]!=0) res[1][4]=a36;
  if (res[1]!=0) res[1][5]=a36;
  if (res[1]!=0) res[1][6]=a36;
  if (res[1]!=0) res[1][7]=a36;
  a10=sin(a10);
  a10=(a16*a10);
  a10=(a00+a10);
  a26=(a26*a10);
  a31=(a05*a26);
  a31=(-a31);
  a31=(a03?a31:0);
  a50=(a39*a28);
  a41=(a50*a25);
  a52=(a05*a44);
  a32=(a52*a21);
  a32=(a03?a32:0);
  a41=(a41+a32);
  a32=(a54*a00);
  a32=(a03?a32:0);
  a32=(a03?a32:0);
  a41=(a41+a32);
  a32=(a56*a00);
  a41=(a41+a32);
  a32=(a47*a21);
  a41=(a41+a32);
  a50=(a50*a21);
  a41=(a41-a50);
  a50=(a57*a00);
  a50=(-a50);
  a50=(a03?a50:0);
  a50=(a03?a50:0);
  a41=(a41+a50);
  a50=(a58*a00);
  a41=(a41-a50);
  a52=(a52*a25);
  a52=(-a52);
  a52=(a03?a52:0);
  a41=(a41+a52);
  a52=(a47*a25);
  a41=(a41-a52);
  a31=(a31+a41);
  a52=(a31/a42);
  if (res[1]!=0) res[1][8]=a52;
  a55=(a55*a10);
  a54=(a44*a54);
  a54=(a03?a54:0);
  a54=(a03?a54:0);
  a52=(a44*a56);
  a54=(a54+a52);
  a56=(a56*a04);
  a56=(a03?a56:0);
  a54=(a54+a56);
  a45=(a05*a45);
  a45=(a00*a45);
  a56=(a45*a21);
  a56=(a03?a56:0);
  a56=(a03?a56:0);
  a56=(a03?a56:0);
  a54=(a54+a56);
  a57=(a57*a44);
  a57=(-a57);
  a57=(a03?a57:0);
  a57=(a03?a57:0);
  a54=(a54+a57);
  a57=(a58*a44);
  a54=(a54-a57);
  a58=(a58*a04);
  a58=(-a58);
  a58=(a03?a58:0);
  a54=(a54+a58);
  a45=(a25*a45);
  a45=(-a45);
  a45=(a03?a45:0);
  a45=(a03?a45:0);
  a45=(a03?a45:0);
  a54=(a54+a45);
  a55=(a55-a54);
  a45=(a55/a42);
  if (res[1]!=0) res[1][9]=a45;
  if (res[1]!=0) res[1][10]=a36;
  a26=(a39*a26);
  a45=(a35*a25);
  a58=(a05*a28);
  a04=(a58*a21);
  a45=(a45+a04);
  a45=(a03?a45:0);
  a04=(a39*a44);
  a57=(a04*a21);
  a45=(a45+a57);
  a57=(a35*a21);
  a57=(-a57);
  a57=(a03?a57:0);
  a45=(a45+a57);
  a58=(a25*a58);
  a58=(-a58);
  a58=(a03?a58:0);
  a45=(a45+a58);
  a25=(a25*a04);
  a45=(a45-a25);
  a26=(a26-a45);
  a25=(a26/a42);
  a25=(-a25);
  if (res[1]!=0) res[1][11]=a25;
  a20=(-a20);
  a25=sin(a20);
  a25=(a14*a25);
  a25=(a00+a25);
  a23=(-a23);
  a04=sin(a23);
  a04=(a22*a04);
  a25=(a25-a04);
  a35=(a35*a25);
  a35=(-a35);
  a35=(a03?a35:0);
  a35=(a35+a41);
  a41=(a35/a42);
  if (res[1]!=0) res[1][12]=a41;
  a48=(a48*a25);
  a48=(a48-a54);
  a54=(a48/a42);
  if (res[1]!=0) res[1][13]=a54;
  a54=(a51*a25);
  a41=(a54/a42);
  if (res[1]!=0) res[1][14]=a41;
  a47=(a47*a25);
  a47=(a47-a45);
  a45=(a47/a42);
  a45=(-a45);
  if (res[1]!=0) res[1][15]=a45;
  a45=arg[0]? arg[0][10] : 0;
  a41=arg[5]? arg[5][0] : 0;
  a04=arg[0]? arg[0][9] : 0;
  a58=arg[0]? arg[0][7] : 0;
  a15=(a19-a15);
  a58=(a58-a15);
  a58=(a58-a09);
  a57=arg[0]? arg[0][8] : 0;
  a57=(a58-a57);
  a56=arg[3]? arg[3][0] : 0;
  a57=(a57*a56);
  a04=(a04?a57:0);
  a41=(a41+a04);
  a04=casadi_fmax(a36,a41);
  a45=(a45?a04:0);
  a04=arg[0]? arg[0][11] : 0;
  a04=(a04?a41:0);
  a45=(a45+a04);
  if (res[2]!=0) res[2][0]=a45;
  a04=-1.5707963267948966e+00;
  a02=(a02?a04:0);
  a05=acos(a05);
  a05=(-a05);
  a03=(a03?a05:0);
  a02=(a02+a03);
  a03=(-a02);
  if (res[3]!=0) res[3][0]=a03;
  if (res[4]!=0) res[4][0]=a43;
  a43=(-a06);
  if (res[4]!=0) res[4][1]=a43;
  if (res[4]!=0) res[4][2]=a20;
  if (res[4]!=0) res[4][3]=a23;
  if (res[5]!=0) res[5][0]=a58;
  if (res[6]!=0) res[6][0]=a36;
  if (res[6]!=0) res[6][1]=a00;
  a06=cos(a06);
  a06=(a16*a06);
  a06=(a28-a06);
  if (res[6]!=0) res[6][2]=a06;
  a09=sin(a09);
  a27=(a27*a09);
  a27=(a00-a27);
  a17=(a17+a27);
  if (res[6]!=0) res[6][3]=a17;
  a17=arg[0]? arg[0][12] : 0;
  a09=(a17-a19);
  a58=cos(a09);
  a58=(a22*a58);
  a58=(a28-a58);
  a23=cos(a15);
  a23=(a14*a23);
  a23=(a58+a23);
  if (res[6]!=0) res[6][4]=a23;
  a09=sin(a09);
  a09=(a22*a09);
  a09=(a27+a09);
  a15=sin(a15);
  a14=(a14*a15);
  a14=(a09+a14);
  if (res[6]!=0) res[6][5]=a14;
  if (res[6]!=0) res[6][6]=a58;
  if (res[6]!=0) res[6][7]=a09;
  if (res[6]!=0) res[6][8]=a28;
  if (res[6]!=0) res[6][9]=a27;
  a27=3.1415926535897931e+00;
  a27=(a27+a08);
  a27=(a27-a07);
  if (res[7]!=0) res[7][0]=a27;
  a19=(a19+a17);
  a19=(-a19);
  if (res[7]!=0) res[7][1]=a19;
  a03=sin(a03);
  a19=(-a03);
  if (res[8]!=0) res[8][0]=a19;
  a02=cos(a02);
  if (res[8]!=0) res[8][1]=a02;
  a19=(a02*a00);
  a19=(a19+a44);
  a44=(a03*a19);
  a17=(a03*a00);
  a28=(a28-a17);
  a17=(a02*a28);
  a44=(a44+a17);
  a44=(-a44);
  if (res[8]!=0) res[8][2]=a44;
  if (res[8]!=0) res[8][3]=a36;
  if (res[8]!=0) res[8][4]=a36;
  if (res[8]!=0) res[8][5]=a38;
  a16=(a16*a11);
  a11=(-a16);
  if (res[8]!=0) res[8][6]=a11;
  if (res[8]!=0) res[8][7]=a36;
  if (res[8]!=0) res[8][8]=a36;
  if (res[8]!=0) res[8][9]=a38;
  if (res[8]!=0) res[8][10]=a36;
  a11=(a24*a22);
  a44=(a11-a21);
  if (res[8]!=0) res[8][11]=a44;
  if (res[8]!=0) res[8][12]=a02;
  if (res[8]!=0) res[8][13]=a03;
  a03=(a03*a28);
  a02=(a02*a19);
  a03=(a03-a02);
  a03=(-a03);
  if (res[8]!=0) res[8][14]=a03;
  if (res[8]!=0) res[8][15]=a36;
  if (res[8]!=0) res[8][16]=a38;
  if (res[8]!=0) res[8][17]=a36;
  if (res[8]!=0) res[8][18]=a10;
  if (res[8]!=0) res[8][19]=a36;
  if (res[8]!=0) res[8][20]=a38;
  if (res[8]!=0) res[8][21]=a36;
  if (res[8]!=0) res[8][22]=a36;
  if (res[8]!=0) res[8][23]=a25;
  if (res[9]!=0) res[9][0]=a36;
  a25=arg[0]? arg[0][13] : 0;
  if (res[9]!=0) res[9][1]=a25;
  a16=(a16*a29);
  a16=(a45-a16);
  a16=(a16-a30);
  if (res[9]!=0) res[9][2]=a16;
  a24=(a24*a37);
  a24=(a24*a22);
  a22=arg[0]? arg[0][14] : 0;
  a45=(a45+a22);
  a21=(a21-a11);
  a29=(a29*a21);
  a45=(a45+a29);
  a24=(a24-a45);
  if (res[9]!=0) res[9][3]=a24;
  if (res[10]!=0) res[10][0]=a01;
  a24=(-a18);
  if (res[10]!=0) res[10][1]=a24;
  a39=casadi_fabs(a39);
  a00=(a00*a39);
  a23=(a00-a23);
  a23=(-a23);
  if (res[11]!=0) res[11][0]=a23;
  a00=(a00-a06);
  a00=(-a00);
  if (res[11]!=0) res[11][1]=a00;
  a01=casadi_fabs(a01);
  a01=(a01<=a38);
  a01=(!a01);
  a01=(a01?a38:0);
  a18=casadi_fabs(a18);
  a18=(a18<=a38);
  a18=(!a18);
  a06=2.;
  a18=(a18?a06:0);
  a01=(a01+a18);
  a18=64.;
  a00=(a36<=a00);
  a23=(a36<=a23);
  a23=(a23?a38:0);
  a00=(a00?a23:0);
  a00=(a38-a00);
  a18=(a18*a00);
  a01=(a01+a18);
  a18=128.;
  a36=(a42!=a36);
  a42=casadi_fabs(a42);
  a00=casadi_inf;
  a42=(a42<a00);
  a47=casadi_fabs(a47);
  a47=(a47<a00);
  a54=casadi_fabs(a54);
  a54=(a54<a00);
  a48=casadi_fabs(a48);
  a48=(a48<a00);
  a35=casadi_fabs(a35);
  a35=(a35<a00);
  a26=casadi_fabs(a26);
  a26=(a26<a00);
  a55=casadi_fabs(a55);
  a55=(a55<a00);
  a31=casadi_fabs(a31);
  a31=(a31<a00);
  a46=casadi_fabs(a46);
  a46=(a46<a00);
  a51=casadi_fabs(a51);
  a51=(a51<a00);
  a13=casadi_fabs(a13);
  a13=(a13<a00);
  a34=casadi_fabs(a34);
  a34=(a34<a00);
  a33=casadi_fabs(a33);
  a33=(a33<a00);
  a49=casadi_fabs(a49);
  a49=(a49<a00);
  a53=casadi_fabs(a53);
  a53=(a53<a00);
  a12=casadi_fabs(a12);
  a12=(a12<a00);
  a12=(a12?a38:0);
  a53=(a53?a12:0);
  a49=(a49?a53:0);
  a33=(a33?a49:0);
  a34=(a34?a33:0);
  a13=(a13?a34:0);
  a51=(a51?a13:0);
  a46=(a46?a51:0);
  a31=(a31?a46:0);
  a55=(a55?a31:0);
  a26=(a26?a55:0);
  a35=(a35?a26:0);
  a48=(a48?a35:0);
  a54=(a54?a48:0);
  a47=(a47?a54:0);
  a42=(a42?a47:0);
  a36=(a36?a42:0);
  a38=(a38-a36);
  a18=(a18*a38);
  a01=(a01+a18);
  a18=arg[0]? arg[0][15] : 0;
  a01=(a01+a18);
  if (res[12]!=0) res[12][0]=a01;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f100(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s33;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    case 6: return casadi_s5;
    case 7: return casadi_s4;
    case 8: return casadi_s6;
    case 9: return casadi_s2;
    case 10: return casadi_s4;
    case 11: return casadi_s4;
    case 12: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 13;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 13*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_phase_A_rocker_forward:(c[16x4096],geom[7x4096],loads[3x4096],spring[2x4096],H[1x4096],M_k0[1x4096])->(q0[4x4096],J[16x4096],M_k[1x4096],face_angle[1x4096],theta[4x4096],psi[1x4096],points[10x4096],theta_lower[2x4096],M_eq[24x4096],b_eq[4x4096],s[2x4096],edge_gap[2x4096],status[1x4096]) */
static int casadi_f101(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f101(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_phase_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_phase_A_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_phase_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_phase_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s36;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_phase_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s23;
    case 1: return casadi_s36;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s23;
    case 5: return casadi_s13;
    case 6: return casadi_s37;
    case 7: return casadi_s35;
    case 8: return casadi_s38;
    case 9: return casadi_s23;
    case 10: return casadi_s35;
    case 11: return casadi_s35;
    case 12: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_phase_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* map128_step_phase_A_rocker_forward:(c[16x128],geom[7x128],loads[3x128],spring[2x128],H[1x128],M_k0[1x128])->(q0[4x128],J[16x128],M_k[1x128],face_angle[1x128],theta[4x128],psi[1x128],points[10x128],theta_lower[2x128],M_eq[24x128],b_eq[4x128],s[2x128],edge_gap[2x128],status[1x128]) */
static int casadi_f102(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+6;
  for (i=0; i<6; ++i) arg1[i]=arg[i];
  res1 = res+13;
  for (i=0; i<13; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f100(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=16;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (res1[0]) res1[0]+=4;
    if (res1[1]) res1[1]+=16;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=4;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=10;
    if (res1[7]) res1[7]+=2;
    if (res1[8]) res1[8]+=24;
    if (res1[9]) res1[9]+=4;
    if (res1[10]) res1[10]+=2;
    if (res1[11]) res1[11]+=2;
    if (res1[12]) res1[12]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f102(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_phase_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_rocker_forward_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_phase_A_rocker_forward_n_out(void) { return 13;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_phase_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "H";
    case 5: return "M_k0";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_phase_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "q0";
    case 1: return "J";
    case 2: return "M_k";
    case 3: return "face_angle";
    case 4: return "theta";
    case 5: return "psi";
    case 6: return "points";
    case 7: return "theta_lower";
    case 8: return "M_eq";
    case 9: return "b_eq";
    case 10: return "s";
    case 11: return "edge_gap";
    case 12: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s41;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_phase_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s26;
    case 1: return casadi_s41;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s26;
    case 5: return casadi_s17;
    case 6: return casadi_s42;
    case 7: return casadi_s40;
    case 8: return casadi_s43;
    case 9: return casadi_s26;
    case 10: return casadi_s40;
    case 11: return casadi_s40;
    case 12: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12;
  if (sz_res) *sz_res = 26;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 60;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_phase_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 12*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 26*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 60*sizeof(casadi_real);
  return 0;
}

/* step_phase_A_rocker_forward_consts:(geom[7],loads[3],spring[2])->(c[16]) */
static int casadi_f103(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[1]? arg[1][0] : 0;
  a03=3.;
  a04=arg[1]? arg[1][1] : 0;
  a06=(a03*a04);
  a06=(a05+a06);
  if (res[0]!=0) res[0][2]=a06;
  a06=arg[0]? arg[0][2] : 0;
  a07=arg[0]? arg[0][3] : 0;
  a08=arg[0]? arg[0][6] : 0;
  a09=cos(a08);
  a09=(a07*a09);
  a09=(a06-a09);
  a10=casadi_sq(a09);
  a11=sin(a08);
  a12=casadi_sq(a11);
  a13=casadi_sq(a07);
  a12=(a12*a13);
  a10=(a10+a12);
  a10=sqrt(a10);
  if (res[0]!=0) res[0][3]=a10;
  a11=(a11*a07);
  a11=atan2(a11,a09);
  if (res[0]!=0) res[0][4]=a11;
  a09=arg[1]? arg[1][2] : 0;
  a10=(a05*a09);
  if (res[0]!=0) res[0][5]=a10;
  a10=arg[0]? arg[0][4] : 0;
  a10=casadi_sq(a10);
  if (res[0]!=0) res[0][6]=a10;
  a10=-3.1415926535897931e+00;
  a12=(a08+a10);
  if (res[0]!=0) res[0][7]=a12;
  a10=(a08+a10);
  a12=sin(a02);
  a12=(a12*a01);
  a12=(-a12);
  a13=cos(a02);
  a13=(a01*a13);
  a00=(a00-a13);
  a12=atan2(a12,a00);
  a02=(a12-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a08);
  a02=(a07*a02);
  a06=(a06-a02);
  a02=casadi_sq(a06);
  a00=sin(a08);
  a13=casadi_sq(a00);
  a14=casadi_sq(a07);
  a13=(a13*a14);
  a02=(a02+a13);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a07);
  a00=atan2(a00,a06);
  a01=(a01-a00);
  a10=(a10-a01);
  a10=(a10-a12);
  if (res[0]!=0) res[0][8]=a10;
  a12=arg[2]? arg[2][0] : 0;
  a01=0.;
  a00=(a12==a01);
  a00=(!a00);
  if (res[0]!=0) res[0][9]=a00;
  a00=arg[2]? arg[2][1] : 0;
  a00=(a01<a00);
  if (res[0]!=0) res[0][10]=a00;
  a00=(!a00);
  if (res[0]!=0) res[0][11]=a00;
  a11=(a11+a08);
  if (res[0]!=0) res[0][12]=a11;
  a03=(a03*a04);
  a03=(a05+a03);
  if (res[0]!=0) res[0][13]=a03;
  a05=(a05*a09);
  if (res[0]!=0) res[0][14]=a05;
  a05=256.;
  a09=1.;
  a12=(a12==a01);
  a01=(a12?a09:0);
  a12=(!a12);
  a10=casadi_fabs(a10);
  a03=casadi_inf;
  a10=(a10<a03);
  a10=(a10?a09:0);
  a12=(a12?a10:0);
  a01=(a01+a12);
  a09=(a09-a01);
  a05=(a05*a09);
  if (res[0]!=0) res[0][15]=a05;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f103(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_phase_A_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_consts_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int step_phase_A_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_phase_A_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_phase_A_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_phase_A_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s33;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_phase_A_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_rocker_forward:(c[14],geom[7],loads[3],spring[2],cohesion,H,M_k0,drive[3],friction)->(tangential[3],vertical[3],push,M_k,margins[6],min_margin,status) */
static int casadi_f104(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57;
  a00=arg[5]? arg[5][0] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a01=(a00/a01);
  a02=casadi_fabs(a01);
  a03=1.;
  a02=(a02<=a03);
  a02=(!a02);
  a02=(a02?a03:0);
  a04=arg[1]? arg[1][1] : 0;
  a05=arg[0]? arg[0][1] : 0;
  a01=(-a01);
  a01=asin(a01);
  a05=(a05+a01);
  a01=arg[1]? arg[1][5] : 0;
  a06=(a05-a01);
  a07=sin(a06);
  a07=(a04*a07);
  a08=arg[0]? arg[0][2] : 0;
  a07=(a07/a08);
  a08=casadi_fabs(a07);
  a08=(a08<=a03);
  a08=(!a08);
  a09=2.;
  a08=(a08?a09:0);
  a02=(a02+a08);
  a08=64.;
  a09=0.;
  a10=arg[1]? arg[1][4] : 0;
  a11=(a10<=a00);
  a12=(a11?a03:0);
  a11=(!a11);
  a00=(a10-a00);
  a13=casadi_sq(a00);
  a14=arg[0]? arg[0][3] : 0;
  a13=(a13/a14);
  a13=(a03-a13);
  a13=sqrt(a13);
  a13=(a11?a13:0);
  a12=(a12+a13);
  a13=casadi_fabs(a12);
  a13=(a10*a13);
  a14=arg[1]? arg[1][0] : 0;
  a15=cos(a05);
  a15=(a14*a15);
  a06=cos(a06);
  a06=(a04*a06);
  a06=(a15-a06);
  a06=(a13-a06);
  a06=(-a06);
  a06=(a09<=a06);
  a16=arg[1]? arg[1][3] : 0;
  a17=arg[0]? arg[0][4] : 0;
  a07=asin(a07);
  a17=(a17-a07);
  a17=cos(a17);
  a17=(a16*a17);
  a17=(a15-a17);
  a18=arg[1]? arg[1][2] : 0;
  a19=arg[0]? arg[0][5] : 0;
  a20=(a07-a19);
  a21=cos(a20);
  a21=(a18*a21);
  a17=(a17+a21);
  a13=(a13-a17);
  a13=(-a13);
  a13=(a09<=a13);
  a13=(a13?a03:0);
  a06=(a06?a13:0);
  a06=(a03-a06);
  a08=(a08*a06);
  a02=(a02+a08);
  a08=128.;
  a06=(a00/a10);
  a19=(a19-a07);
  a07=-3.1415926535897931e+00;
  a19=(a19+a07);
  a07=cos(a19);
  a07=(a18*a07);
  a13=arg[1]? arg[1][6] : 0;
  a13=(a19+a13);
  a17=cos(a13);
  a17=(a16*a17);
  a21=(a07-a17);
  a22=(a06*a21);
  a23=(a12*a10);
  a24=(a15-a23);
  a25=(a06*a24);
  a25=(a11?a25:0);
  a26=(-a05);
  a26=sin(a26);
  a14=(a14*a26);
  a26=(a11?a00:0);
  a26=(a14+a26);
  a27=(a12*a26);
  a25=(a25+a27);
  a25=(a22*a25);
  a25=(-a25);
  a25=(a11?a25:0);
  a27=(a12*a21);
  a01=(a01-a05);
  a28=cos(a01);
  a29=(a28*a04);
  a30=(a12*a29);
  a26=(a06*a26);
  a26=(a11?a26:0);
  a26=(a30+a26);
  a24=(a12*a24);
  a26=(a26-a24);
  a26=(a27*a26);
  a25=(a25+a26);
  a26=casadi_sq(a06);
  a24=(a28*a26);
  a24=(a24*a21);
  a24=(a24*a04);
  a24=(a11?a24:0);
  a24=(a11?a24:0);
  a25=(a25+a24);
  a24=(a25!=a09);
  a31=casadi_fabs(a25);
  a32=casadi_inf;
  a31=(a31<a32);
  a19=(-a19);
  a19=sin(a19);
  a18=(a18*a19);
  a18=(a10+a18);
  a13=(-a13);
  a13=sin(a13);
  a16=(a16*a13);
  a18=(a18-a16);
  a16=(a30*a18);
  a13=(a06*a29);
  a19=(a13*a17);
  a33=(a06*a15);
  a34=(a33*a07);
  a19=(a19+a34);
  a19=(a11?a19:0);
  a34=(a12*a14);
  a35=(a34*a07);
  a19=(a19+a35);
  a35=(a13*a07);
  a35=(-a35);
  a35=(a11?a35:0);
  a19=(a19+a35);
  a33=(a17*a33);
  a33=(-a33);
  a33=(a11?a33:0);
  a19=(a19+a33);
  a34=(a17*a34);
  a19=(a19-a34);
  a16=(a16-a19);
  a34=casadi_fabs(a16);
  a34=(a34<a32);
  a33=casadi_sq(a12);
  a35=(a12*a33);
  a35=(a10*a35);
  a36=(a26*a23);
  a37=(a11?a36:0);
  a37=(a11?a37:0);
  a37=(a35+a37);
  a38=(a26*a15);
  a39=(-a38);
  a39=(a11?a39:0);
  a39=(a11?a39:0);
  a37=(a37+a39);
  a39=(a33*a15);
  a37=(a37-a39);
  a40=(a26*a29);
  a40=(a11?a40:0);
  a40=(a11?a40:0);
  a37=(a37+a40);
  a40=(a33*a29);
  a37=(a37+a40);
  a40=(a37*a18);
  a41=casadi_fabs(a40);
  a41=(a41<a32);
  a38=(a11?a38:0);
  a38=(a11?a38:0);
  a38=(a38+a39);
  a38=(a38-a35);
  a36=(-a36);
  a36=(a11?a36:0);
  a36=(a11?a36:0);
  a38=(a38+a36);
  a36=(a38*a18);
  a39=(a26*a07);
  a42=(a14*a39);
  a42=(a11?a42:0);
  a42=(a11?a42:0);
  a43=(a33*a07);
  a44=(a14*a43);
  a42=(a42+a44);
  a44=(a43*a00);
  a44=(a11?a44:0);
  a42=(a42+a44);
  a44=(a06*a26);
  a44=(a10*a44);
  a45=(a44*a07);
  a45=(a11?a45:0);
  a45=(a11?a45:0);
  a45=(a11?a45:0);
  a42=(a42+a45);
  a26=(a26*a17);
  a45=(a26*a14);
  a45=(-a45);
  a45=(a11?a45:0);
  a45=(a11?a45:0);
  a42=(a42+a45);
  a33=(a33*a17);
  a45=(a33*a14);
  a42=(a42-a45);
  a00=(a33*a00);
  a00=(-a00);
  a00=(a11?a00:0);
  a42=(a42+a00);
  a44=(a17*a44);
  a44=(-a44);
  a44=(a11?a44:0);
  a44=(a11?a44:0);
  a44=(a11?a44:0);
  a42=(a42+a44);
  a36=(a36-a42);
  a44=casadi_fabs(a36);
  a44=(a44<a32);
  a18=(a13*a18);
  a18=(-a18);
  a18=(a11?a18:0);
  a00=(a12*a15);
  a45=(a00*a17);
  a14=(a06*a14);
  a46=(a14*a07);
  a46=(a11?a46:0);
  a45=(a45+a46);
  a46=(a39*a10);
  a46=(a11?a46:0);
  a46=(a11?a46:0);
  a45=(a45+a46);
  a46=(a43*a10);
  a45=(a45+a46);
  a46=(a30*a07);
  a45=(a45+a46);
  a00=(a00*a07);
  a45=(a45-a00);
  a00=(a26*a10);
  a00=(-a00);
  a00=(a11?a00:0);
  a00=(a11?a00:0);
  a45=(a45+a00);
  a00=(a33*a10);
  a45=(a45-a00);
  a14=(a14*a17);
  a14=(-a14);
  a14=(a11?a14:0);
  a45=(a45+a14);
  a14=(a30*a17);
  a45=(a45-a14);
  a18=(a18+a45);
  a14=casadi_fabs(a18);
  a14=(a14<a32);
  a01=sin(a01);
  a01=(a04*a01);
  a10=(a10+a01);
  a01=(a21*a10);
  a00=(a12*a01);
  a00=(a00-a19);
  a19=casadi_fabs(a00);
  a19=(a19<a32);
  a46=(a11?a39:0);
  a46=(a11?a46:0);
  a46=(a46+a43);
  a47=(-a26);
  a47=(a11?a47:0);
  a47=(a11?a47:0);
  a46=(a46+a47);
  a46=(a46-a33);
  a10=(a46*a10);
  a10=(a10-a42);
  a42=casadi_fabs(a10);
  a42=(a42<a32);
  a01=(a06*a01);
  a01=(-a01);
  a01=(a11?a01:0);
  a01=(a01+a45);
  a45=casadi_fabs(a01);
  a45=(a45<a32);
  a27=(a30-a27);
  a47=casadi_fabs(a27);
  a47=(a47<a32);
  a48=casadi_fabs(a37);
  a48=(a48<a32);
  a49=(a38-a46);
  a50=casadi_fabs(a49);
  a50=(a50<a32);
  a22=(a13-a22);
  a51=(-a22);
  a51=(a11?a51:0);
  a51=casadi_fabs(a51);
  a51=(a51<a32);
  a52=arg[2]? arg[2][1] : 0;
  a53=(a15*a52);
  a29=(a29*a52);
  a53=(a53+a29);
  a29=(a21*a53);
  a54=(a12*a29);
  a55=arg[0]? arg[0][6] : 0;
  a56=arg[2]? arg[2][0] : 0;
  a56=(a17*a56);
  a55=(a55-a56);
  a52=(a21*a52);
  a55=(a55+a52);
  a52=(a30*a55);
  a54=(a54+a52);
  a52=arg[0]? arg[0][7] : 0;
  a30=(a52*a30);
  a30=(a30*a21);
  a54=(a54-a30);
  a30=casadi_fabs(a54);
  a30=(a30<a32);
  a56=(a55*a37);
  a57=casadi_fabs(a56);
  a57=(a57<a32);
  a38=(a55*a38);
  a53=(a53*a46);
  a38=(a38+a53);
  a53=(a26*a23);
  a46=(a39*a15);
  a53=(a53+a46);
  a53=(a11?a53:0);
  a53=(a11?a53:0);
  a43=(a43*a15);
  a53=(a53+a43);
  a17=(a35*a17);
  a53=(a53+a17);
  a26=(a26*a15);
  a26=(-a26);
  a26=(a11?a26:0);
  a26=(a11?a26:0);
  a53=(a53+a26);
  a33=(a33*a15);
  a53=(a53-a33);
  a39=(a39*a23);
  a39=(-a39);
  a39=(a11?a39:0);
  a39=(a11?a39:0);
  a53=(a53+a39);
  a35=(a35*a07);
  a53=(a53-a35);
  a53=(a52*a53);
  a38=(a38-a53);
  a53=casadi_fabs(a38);
  a53=(a53<a32);
  a28=(a06*a28);
  a28=(a28*a52);
  a28=(a28*a21);
  a28=(a28*a04);
  a29=(a06*a29);
  a13=(a13*a55);
  a29=(a29+a13);
  a28=(a28-a29);
  a28=(a11?a28:0);
  a29=casadi_fabs(a28);
  a29=(a29<a32);
  a29=(a29?a03:0);
  a53=(a53?a29:0);
  a57=(a57?a53:0);
  a30=(a30?a57:0);
  a51=(a51?a30:0);
  a50=(a50?a51:0);
  a48=(a48?a50:0);
  a47=(a47?a48:0);
  a45=(a45?a47:0);
  a42=(a42?a45:0);
  a19=(a19?a42:0);
  a14=(a14?a19:0);
  a44=(a44?a14:0);
  a41=(a41?a44:0);
  a34=(a34?a41:0);
  a31=(a31?a34:0);
  a24=(a24?a31:0);
  a03=(a03-a24);
  a08=(a08*a03);
  a02=(a02+a08);
  a08=arg[0]? arg[0][8] : 0;
  a02=(a02+a08);
  a08=(a02==a09);
  a08=(!a08);
  a03=casadi_nan;
  a08=(a08?a03:0);
  a03=arg[0]? arg[0][12] : 0;
  a24=arg[6]? arg[6][0] : 0;
  a31=arg[0]? arg[0][11] : 0;
  a34=arg[0]? arg[0][9] : 0;
  a34=(a34-a20);
  a34=(a34-a05);
  a05=arg[0]? arg[0][10] : 0;
  a34=(a34-a05);
  a05=arg[3]? arg[3][0] : 0;
  a34=(a34*a05);
  a31=(a31?a34:0);
  a24=(a24+a31);
  a31=casadi_fmax(a09,a24);
  a03=(a03?a31:0);
  a31=arg[0]? arg[0][13] : 0;
  a31=(a31?a24:0);
  a03=(a03+a31);
  a27=(a27*a03);
  a31=arg[7]? arg[7][1] : 0;
  a00=(a00*a31);
  a27=(a27+a00);
  a00=arg[7]? arg[7][2] : 0;
  a16=(a16*a00);
  a27=(a27+a16);
  a54=(a54+a27);
  a54=(a54/a25);
  a54=(a08-a54);
  if (res[0]!=0) res[0][0]=a54;
  a27=(a31+a08);
  if (res[0]!=0) res[0][1]=a27;
  a16=(a00+a08);
  if (res[0]!=0) res[0][2]=a16;
  a22=(a22*a03);
  a22=(-a22);
  a22=(a11?a22:0);
  a01=(a01*a31);
  a22=(a22+a01);
  a18=(a18*a00);
  a22=(a22+a18);
  a28=(a28+a22);
  a28=(a28/a25);
  a28=(a28+a08);
  a22=(a06*a28);
  a22=(a11?a22:0);
  a18=(a12*a54);
  a22=(a22+a18);
  if (res[1]!=0) res[1][0]=a22;
  a49=(a49*a03);
  a10=(a10*a31);
  a49=(a49+a10);
  a36=(a36*a00);
  a49=(a49+a36);
  a38=(a38+a49);
  a38=(a38/a25);
  a38=(a38+a08);
  if (res[1]!=0) res[1][1]=a38;
  a37=(a37*a03);
  a40=(a40*a00);
  a37=(a37+a40);
  a56=(a56+a37);
  a56=(a56/a25);
  a56=(a56+a08);
  if (res[1]!=0) res[1][2]=a56;
  a06=(a06*a54);
  a11=(a11?a06:0);
  a12=(a28*a12);
  a11=(a11-a12);
  a11=(-a11);
  if (res[2]!=0) res[2][0]=a11;
  if (res[3]!=0) res[3][0]=a03;
  a03=arg[8]? arg[8][0] : 0;
  a11=(a28*a03);
  a54=casadi_fabs(a54);
  a11=(a11-a54);
  if (res[4]!=0) res[4][0]=a11;
  if (res[4]!=0) res[4][1]=a28;
  a54=(a38<=a09);
  a54=(!a54);
  a12=arg[4]? arg[4][0] : 0;
  a06=(a38*a03);
  a06=(a12+a06);
  a54=(a54?a06:0);
  a27=casadi_fabs(a27);
  a54=(a54-a27);
  if (res[4]!=0) res[4][2]=a54;
  if (res[4]!=0) res[4][3]=a38;
  a09=(a56<=a09);
  a09=(!a09);
  a03=(a56*a03);
  a12=(a12+a03);
  a09=(a09?a12:0);
  a16=casadi_fabs(a16);
  a09=(a09-a16);
  if (res[4]!=0) res[4][4]=a09;
  if (res[4]!=0) res[4][5]=a56;
  a11=casadi_fmin(a11,a28);
  a11=casadi_fmin(a11,a54);
  a11=casadi_fmin(a11,a38);
  a11=casadi_fmin(a11,a09);
  a11=casadi_fmin(a11,a56);
  a11=(a11+a08);
  if (res[5]!=0) res[5][0]=a11;
  if (res[6]!=0) res[6][0]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f104(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s71;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    case 7: return casadi_s1;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s1;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_step_contact_A_rocker_forward:(c[14x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],H[1x4096],M_k0[1x4096],drive[3x4096],friction[1x4096])->(tangential[3x4096],vertical[3x4096],push[1x4096],M_k[1x4096],margins[6x4096],min_margin[1x4096],status[1x4096]) */
static int casadi_f105(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=14;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f105(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_step_contact_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_step_contact_A_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map4096_step_contact_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_step_contact_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s72;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    case 7: return casadi_s12;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_step_contact_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s12;
    case 2: return casadi_s13;
    case 3: return casadi_s13;
    case 4: return casadi_s15;
    case 5: return casadi_s13;
    case 6: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 58;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_step_contact_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 58*sizeof(casadi_real);
  return 0;
}

/* map128_step_contact_A_rocker_forward:(c[14x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],H[1x128],M_k0[1x128],drive[3x128],friction[1x128])->(tangential[3x128],vertical[3x128],push[1x128],M_k[1x128],margins[6x128],min_margin[1x128],status[1x128]) */
static int casadi_f106(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+7;
  for (i=0; i<7; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f104(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=14;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=1;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=3;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=3;
    if (res1[2]) res1[2]+=1;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=6;
    if (res1[5]) res1[5]+=1;
    if (res1[6]) res1[6]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f106(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_step_contact_A_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_step_contact_A_rocker_forward_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real map128_step_contact_A_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "H";
    case 6: return "M_k0";
    case 7: return "drive";
    case 8: return "friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_step_contact_A_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tangential";
    case 1: return "vertical";
    case 2: return "push";
    case 3: return "M_k";
    case 4: return "margins";
    case 5: return "min_margin";
    case 6: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s73;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    case 7: return casadi_s16;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_step_contact_A_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s16;
    case 2: return casadi_s17;
    case 3: return casadi_s17;
    case 4: return casadi_s19;
    case 5: return casadi_s17;
    case 6: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 14;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 58;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_step_contact_A_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 14*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 58*sizeof(casadi_real);
  return 0;
}

/* step_contact_A_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion)->(c[14]) */
static int casadi_f107(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[0]? arg[0][1] : 0;
  a02=arg[0]? arg[0][5] : 0;
  a03=cos(a02);
  a03=(a01*a03);
  a03=(a00-a03);
  a04=casadi_sq(a03);
  a05=sin(a02);
  a06=casadi_sq(a05);
  a07=casadi_sq(a01);
  a06=(a06*a07);
  a04=(a04+a06);
  a04=sqrt(a04);
  if (res[0]!=0) res[0][0]=a04;
  a05=(a05*a01);
  a05=(-a05);
  a05=atan2(a05,a03);
  if (res[0]!=0) res[0][1]=a05;
  a05=arg[0]? arg[0][2] : 0;
  a03=arg[0]? arg[0][3] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a06=cos(a04);
  a06=(a03*a06);
  a06=(a05-a06);
  a07=casadi_sq(a06);
  a08=sin(a04);
  a09=casadi_sq(a08);
  a10=casadi_sq(a03);
  a09=(a09*a10);
  a07=(a07+a09);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[0]? arg[0][4] : 0;
  a07=casadi_sq(a07);
  if (res[0]!=0) res[0][3]=a07;
  a08=(a08*a03);
  a08=atan2(a08,a06);
  a06=(a08+a04);
  if (res[0]!=0) res[0][4]=a06;
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[1]? arg[1][0] : 0;
  a06=arg[1]? arg[1][2] : 0;
  a06=(a08*a06);
  if (res[0]!=0) res[0][6]=a06;
  a06=3.;
  a07=arg[1]? arg[1][1] : 0;
  a06=(a06*a07);
  a08=(a08+a06);
  if (res[0]!=0) res[0][7]=a08;
  a08=256.;
  a06=1.;
  a07=arg[2]? arg[2][0] : 0;
  a09=0.;
  a10=(a07==a09);
  a11=(a10?a06:0);
  a10=(!a10);
  a12=-3.1415926535897931e+00;
  a13=(a04+a12);
  a14=sin(a02);
  a14=(a14*a01);
  a14=(-a14);
  a15=cos(a02);
  a15=(a01*a15);
  a00=(a00-a15);
  a14=atan2(a14,a00);
  a02=(a14-a02);
  a02=sin(a02);
  a01=(a01*a02);
  a02=cos(a04);
  a02=(a03*a02);
  a05=(a05-a02);
  a02=casadi_sq(a05);
  a00=sin(a04);
  a15=casadi_sq(a00);
  a16=casadi_sq(a03);
  a15=(a15*a16);
  a02=(a02+a15);
  a02=sqrt(a02);
  a01=(a01/a02);
  a01=asin(a01);
  a00=(a00*a03);
  a00=atan2(a00,a05);
  a01=(a01-a00);
  a13=(a13-a01);
  a13=(a13-a14);
  a14=casadi_fabs(a13);
  a01=casadi_inf;
  a14=(a14<a01);
  a14=(a14?a06:0);
  a10=(a10?a14:0);
  a11=(a11+a10);
  a06=(a06-a11);
  a08=(a08*a06);
  if (res[0]!=0) res[0][8]=a08;
  a04=(a04+a12);
  if (res[0]!=0) res[0][9]=a04;
  if (res[0]!=0) res[0][10]=a13;
  a07=(a07==a09);
  a07=(!a07);
  if (res[0]!=0) res[0][11]=a07;
  a07=arg[2]? arg[2][1] : 0;
  a09=(a09<a07);
  if (res[0]!=0) res[0][12]=a09;
  a09=(!a09);
  if (res[0]!=0) res[0][13]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f107(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void step_contact_A_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_consts_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int step_contact_A_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real step_contact_A_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* step_contact_A_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* step_contact_A_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s71;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int step_contact_A_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_grip_limit_C_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f108(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52;
  a00=arg[0]? arg[0][19] : 0;
  a01=1.;
  a02=arg[0]? arg[0][11] : 0;
  a03=1.0000000000000000e-14;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a06=(a06?a01:0);
  a05=(a04-a05);
  a08=casadi_sq(a05);
  a09=arg[0]? arg[0][0] : 0;
  a08=(a08/a09);
  a08=(a01-a08);
  a08=sqrt(a08);
  a08=(a07?a08:0);
  a06=(a06+a08);
  a08=(a06*a04);
  a09=(a05/a04);
  a10=casadi_sq(a09);
  a11=(a08*a10);
  a12=arg[0]? arg[0][1] : 0;
  a13=(a10*a12);
  a11=(a11+a13);
  a11=(a07?a11:0);
  a11=(a07?a11:0);
  a13=casadi_sq(a06);
  a14=(a13*a12);
  a11=(a11+a14);
  a14=(a06*a13);
  a14=(a04*a14);
  a11=(a11+a14);
  a14=arg[0]? arg[0][2] : 0;
  a15=(a10*a14);
  a15=(-a15);
  a15=(a07?a15:0);
  a15=(a07?a15:0);
  a11=(a11+a15);
  a15=(a13*a14);
  a11=(a11-a15);
  a15=arg[0]? arg[0][3] : 0;
  a15=(a11*a15);
  a16=arg[0]? arg[0][6] : 0;
  a17=(a05*a13);
  a18=arg[0]? arg[0][4] : 0;
  a19=(a18*a10);
  a19=(a07?a19:0);
  a17=(a17+a19);
  a17=(a07?a17:0);
  a19=(a18*a13);
  a17=(a17+a19);
  a19=(a09*a10);
  a04=(a04*a19);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a17=(a17+a04);
  a04=arg[0]? arg[0][5] : 0;
  a19=(a04*a10);
  a19=(-a19);
  a19=(a07?a19:0);
  a19=(a07?a19:0);
  a17=(a17+a19);
  a19=(a04*a13);
  a17=(a17-a19);
  a19=(a16*a17);
  a20=(a15+a19);
  a05=(a07?a05:0);
  a05=(a05+a18);
  a21=arg[0]? arg[0][7] : 0;
  a05=(a05-a21);
  a21=(a09*a05);
  a21=(-a21);
  a21=(a07?a21:0);
  a08=(a08+a12);
  a08=(a08-a14);
  a22=(a06*a08);
  a21=(a21-a22);
  a22=(a01+a21);
  a23=(a06*a16);
  a24=arg[0]? arg[0][8] : 0;
  a08=(a09*a08);
  a08=(a07?a08:0);
  a05=(a06*a05);
  a08=(a08-a05);
  a08=(a09*a08);
  a05=(a24*a08);
  a05=(a07?a05:0);
  a05=(a23+a05);
  a22=(a22*a05);
  a05=(a06*a24);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a09*a25);
  a27=arg[1]? arg[1][1] : 0;
  a26=(a26*a27);
  a26=(a07?a26:0);
  a26=(a21+a26);
  a26=(a05*a26);
  a22=(a22-a26);
  a21=(a24*a21);
  a21=(a16+a21);
  a08=(a08*a21);
  a08=(-a08);
  a08=(a07?a08:0);
  a22=(a22+a08);
  a08=(a06*a25);
  a08=(a08*a27);
  a21=-1.;
  a26=(a09*a24);
  a28=(a07?a26:0);
  a28=(a21+a28);
  a08=(a08*a28);
  a22=(a22+a08);
  a08=(a20/a22);
  a28=arg[8]? arg[8][0] : 0;
  a29=(a08*a28);
  a29=(a29+a21);
  a30=arg[0]? arg[0][10] : 0;
  a30=(a11*a30);
  a17=(a24*a17);
  a31=(a30+a17);
  a32=(a31/a22);
  a33=(a32*a28);
  a33=(a21-a33);
  a34=(a29*a33);
  a30=(a30+a19);
  a19=(a30/a22);
  a35=(a19*a28);
  a15=(a15+a17);
  a17=(a15/a22);
  a36=(a17*a28);
  a37=(a35*a36);
  a34=(a34+a37);
  a37=casadi_fabs(a34);
  a03=(a03<a37);
  a02=(a02&&a03);
  a37=0.;
  a38=arg[0]? arg[0][12] : 0;
  a39=(a09*a38);
  a40=arg[0]? arg[0][13] : 0;
  a39=(a39*a40);
  a39=(-a39);
  a39=(a07?a39:0);
  a41=(a39/a22);
  a42=arg[9]? arg[9][0] : 0;
  a43=(a41*a42);
  a06=(a06*a40);
  a44=(a06*a38);
  a45=(a44/a22);
  a43=(a43+a45);
  a46=(a09*a16);
  a47=(a04*a46);
  a48=(a18*a26);
  a47=(a47+a48);
  a48=arg[0]? arg[0][14] : 0;
  a49=(a10*a48);
  a49=(a07?a49:0);
  a47=(a47+a49);
  a47=(a07?a47:0);
  a48=(a48*a13);
  a47=(a47+a48);
  a48=(a05*a12);
  a47=(a47+a48);
  a48=(a23*a14);
  a47=(a47+a48);
  a48=(a04*a26);
  a48=(-a48);
  a48=(a07?a48:0);
  a47=(a47+a48);
  a48=(a18*a46);
  a48=(-a48);
  a48=(a07?a48:0);
  a47=(a47+a48);
  a48=arg[0]? arg[0][15] : 0;
  a49=(a10*a48);
  a49=(-a49);
  a49=(a07?a49:0);
  a49=(a07?a49:0);
  a47=(a47+a49);
  a49=(a05*a14);
  a47=(a47-a49);
  a48=(a48*a13);
  a47=(a47-a48);
  a48=(a23*a12);
  a47=(a47-a48);
  a48=(a47/a22);
  a49=(a48*a42);
  a50=(a04*a23);
  a51=(a18*a05);
  a50=(a50+a51);
  a51=(a26*a14);
  a51=(a07?a51:0);
  a50=(a50+a51);
  a51=(a46*a12);
  a51=(a07?a51:0);
  a50=(a50+a51);
  a04=(a04*a05);
  a50=(a50-a04);
  a18=(a18*a23);
  a50=(a50-a18);
  a26=(a26*a12);
  a26=(-a26);
  a26=(a07?a26:0);
  a50=(a50+a26);
  a46=(a46*a14);
  a46=(-a46);
  a46=(a07?a46:0);
  a50=(a50+a46);
  a46=(a50/a22);
  a49=(a49-a46);
  a14=arg[4]? arg[4][0] : 0;
  a26=arg[0]? arg[0][16] : 0;
  a26=(a11*a26);
  a12=(a26*a24);
  a18=arg[0]? arg[0][17] : 0;
  a18=(a11*a18);
  a12=(a12-a18);
  a10=(a07?a10:0);
  a10=(a07?a10:0);
  a10=(a10+a13);
  a24=(a24*a10);
  a38=(a24*a38);
  a12=(a12+a38);
  a38=(a12/a22);
  a13=(a38*a28);
  a13=(a14+a13);
  a23=(a35*a13);
  a16=(a16*a26);
  a18=(a18-a16);
  a16=arg[0]? arg[0][18] : 0;
  a16=(a16*a10);
  a16=(a16*a27);
  a18=(a18-a16);
  a16=(a18/a22);
  a26=(a16*a28);
  a26=(a14+a26);
  a04=(a26*a33);
  a23=(a23-a04);
  a23=(a23/a34);
  a04=(a49*a23);
  a13=(a29*a13);
  a26=(a26*a36);
  a13=(a13+a26);
  a13=(a13/a34);
  a26=(a49*a13);
  a04=(a04-a26);
  a04=(a03?a04:0);
  a43=(a43+a04);
  a04=(a37<=a43);
  a04=(a04&&a01);
  a02=(a02&&a04);
  a04=(!a02);
  a26=(a01&&a04);
  a05=9.9999999999999998e-13;
  a51=(a06/a22);
  a40=(a40*a09);
  a40=(-a40);
  a07=(a07?a40:0);
  a40=(a07/a22);
  a42=(a40*a42);
  a42=(a51+a42);
  a09=casadi_fabs(a42);
  a09=casadi_fmax(a01,a09);
  a52=casadi_fabs(a49);
  a09=casadi_fmax(a09,a52);
  a05=(a05*a09);
  a10=(a10*a25);
  a27=(a27*a10);
  a27=(a11+a27);
  a10=(a27/a22);
  a25=(a10*a28);
  a33=(a25*a33);
  a11=(a11+a24);
  a24=(a11/a22);
  a09=(a24*a28);
  a35=(a35*a09);
  a33=(a33+a35);
  a33=(a33/a34);
  a35=(a49*a33);
  a25=(a25*a36);
  a29=(a29*a09);
  a25=(a25-a29);
  a25=(a25/a34);
  a49=(a49*a25);
  a35=(a35+a49);
  a35=(a03?a35:0);
  a42=(a42+a35);
  a35=casadi_fabs(a42);
  a05=(a05<a35);
  a05=(a03&&a05);
  a26=(a26&&a05);
  a26=(a26&&a01);
  a35=(a37<a42);
  a35=(!a35);
  a35=(a26&&a35);
  a49=(!a35);
  a26=(a26&&a49);
  a43=(a43/a42);
  a34=(-a43);
  a34=(a05?a34:0);
  a34=(a26?a34:0);
  a29=(a34<a37);
  a00=(a00&&a29);
  a00=(!a00);
  a34=(a00?a34:0);
  a29=arg[0]? arg[0][20] : 0;
  a09=128.;
  a36=(a22!=a37);
  a22=casadi_fabs(a22);
  a52=casadi_inf;
  a22=(a22<a52);
  a50=casadi_fabs(a50);
  a50=(a50<a52);
  a47=casadi_fabs(a47);
  a47=(a47<a52);
  a31=casadi_fabs(a31);
  a31=(a31<a52);
  a30=casadi_fabs(a30);
  a30=(a30<a52);
  a15=casadi_fabs(a15);
  a15=(a15<a52);
  a20=casadi_fabs(a20);
  a20=(a20<a52);
  a06=casadi_fabs(a06);
  a06=(a06<a52);
  a07=casadi_fabs(a07);
  a07=(a07<a52);
  a11=casadi_fabs(a11);
  a11=(a11<a52);
  a27=casadi_fabs(a27);
  a27=(a27<a52);
  a44=casadi_fabs(a44);
  a44=(a44<a52);
  a39=casadi_fabs(a39);
  a39=(a39<a52);
  a12=casadi_fabs(a12);
  a12=(a12<a52);
  a18=casadi_fabs(a18);
  a18=(a18<a52);
  a18=(a18?a01:0);
  a12=(a12?a18:0);
  a39=(a39?a12:0);
  a44=(a44?a39:0);
  a27=(a27?a44:0);
  a11=(a11?a27:0);
  a07=(a07?a11:0);
  a06=(a06?a07:0);
  a20=(a20?a06:0);
  a15=(a15?a20:0);
  a15=(a47?a15:0);
  a15=(a50?a15:0);
  a30=(a30?a15:0);
  a31=(a31?a30:0);
  a47=(a47?a31:0);
  a50=(a50?a47:0);
  a22=(a22?a50:0);
  a36=(a36?a22:0);
  a36=(a01-a36);
  a09=(a09*a36);
  a29=(a29+a09);
  a09=arg[0]? arg[0][21] : 0;
  a29=(a29+a09);
  a09=(a29==a37);
  a36=(!a09);
  a22=casadi_nan;
  a22=(a36?a22:0);
  a34=(a34+a22);
  if (res[0]!=0) res[0][0]=a34;
  a23=(a03?a23:0);
  a33=(a33*a43);
  a33=(-a33);
  a33=(a03?a33:0);
  a33=(a05?a33:0);
  a33=(a23+a33);
  a33=(a26?a33:0);
  a34=(!a26);
  a23=(a02?a23:0);
  a23=(a34?a23:0);
  a33=(a33+a23);
  a23=(a33+a22);
  if (res[0]!=0) res[0][1]=a23;
  a13=(-a13);
  a13=(a03?a13:0);
  a25=(a25*a43);
  a25=(-a25);
  a03=(a03?a25:0);
  a03=(a05?a03:0);
  a03=(a13+a03);
  a03=(a26?a03:0);
  a02=(a02?a13:0);
  a02=(a34?a02:0);
  a03=(a03+a02);
  a02=(a03+a22);
  if (res[0]!=0) res[0][2]=a02;
  a08=(a08*a33);
  a10=(a10*a43);
  a10=(-a10);
  a10=(a05?a10:0);
  a10=(a26?a10:0);
  a10=(a00?a10:0);
  a08=(a08-a10);
  a19=(a19*a03);
  a08=(a08+a19);
  a16=(a16+a08);
  a08=(a16+a22);
  if (res[1]!=0) res[1][0]=a08;
  a24=(a24*a43);
  a24=(-a24);
  a24=(a05?a24:0);
  a24=(a26?a24:0);
  a24=(a00?a24:0);
  a17=(a17*a33);
  a24=(a24-a17);
  a32=(a32*a03);
  a24=(a24-a32);
  a38=(a38+a24);
  a24=(a38+a22);
  if (res[1]!=0) res[1][1]=a24;
  a40=(a40*a43);
  a40=(-a40);
  a40=(a05?a40:0);
  a40=(a26?a40:0);
  a40=(a00?a40:0);
  a24=(a48*a33);
  a40=(a40+a24);
  a48=(a48*a03);
  a40=(a40+a48);
  a41=(a41+a40);
  a40=(a41+a22);
  if (res[1]!=0) res[1][2]=a40;
  a40=(a46*a33);
  a51=(a51*a43);
  a51=(-a51);
  a51=(a05?a51:0);
  a51=(a26?a51:0);
  a51=(a00?a51:0);
  a40=(a40-a51);
  a46=(a46*a03);
  a40=(a40+a46);
  a40=(a40-a45);
  a45=(a40+a22);
  if (res[1]!=0) res[1][3]=a45;
  a45=arg[5]? arg[5][0] : 0;
  a46=arg[5]? arg[5][3] : 0;
  a46=(a46*a43);
  a46=(-a46);
  a46=(a05?a46:0);
  a46=(a26?a46:0);
  a46=(a00?a46:0);
  a45=(a45+a46);
  a46=(a45+a22);
  if (res[2]!=0) res[2][0]=a46;
  a46=arg[5]? arg[5][1] : 0;
  a51=arg[5]? arg[5][4] : 0;
  a51=(a51*a43);
  a51=(-a51);
  a51=(a05?a51:0);
  a51=(a26?a51:0);
  a51=(a00?a51:0);
  a46=(a46+a51);
  a51=(a46+a22);
  if (res[2]!=0) res[2][1]=a51;
  a51=arg[5]? arg[5][2] : 0;
  a48=arg[5]? arg[5][5] : 0;
  a48=(a48*a43);
  a48=(-a48);
  a05=(a05?a48:0);
  a26=(a26?a05:0);
  a00=(a00?a26:0);
  a51=(a51+a00);
  a22=(a51+a22);
  if (res[2]!=0) res[2][2]=a22;
  a42=(a35?a42:0);
  if (res[3]!=0) res[3][0]=a42;
  a35=(a35?a01:0);
  a01=2.;
  a04=(a04?a01:0);
  a34=(a34?a04:0);
  a49=(a49?a34:0);
  a35=(a35+a49);
  a49=(a35==a37);
  a45=(a37<a45);
  a46=(a37<a46);
  a45=(a45&&a46);
  a51=(a37<a51);
  a45=(a45&&a51);
  a51=-1.0000000000000001e-09;
  a46=(a51<=a33);
  a34=(a51<=a16);
  a16=(a28*a16);
  a16=(a14+a16);
  a04=1.0000000000000001e-09;
  a16=(a16+a04);
  a33=(a33<=a16);
  a16=(a51<=a03);
  a01=(a51<=a38);
  a28=(a28*a38);
  a14=(a14+a28);
  a14=(a14+a04);
  a03=(a03<=a14);
  a37=(a37<a41);
  a51=(a51<=a40);
  a51=(!a51);
  a40=8.;
  a51=(a51?a40:0);
  a51=(a37?a51:0);
  a37=(!a37);
  a40=7.;
  a37=(a37?a40:0);
  a51=(a51+a37);
  a51=(a03?a51:0);
  a03=(!a03);
  a37=6.;
  a03=(a03?a37:0);
  a51=(a51+a03);
  a51=(a01?a51:0);
  a01=(!a01);
  a03=5.;
  a01=(a01?a03:0);
  a51=(a51+a01);
  a51=(a16?a51:0);
  a16=(!a16);
  a01=4.;
  a16=(a16?a01:0);
  a51=(a51+a16);
  a51=(a33?a51:0);
  a33=(!a33);
  a33=(a33?a37:0);
  a51=(a51+a33);
  a51=(a34?a51:0);
  a34=(!a34);
  a34=(a34?a03:0);
  a51=(a51+a34);
  a51=(a46?a51:0);
  a46=(!a46);
  a46=(a46?a01:0);
  a51=(a51+a46);
  a51=(a45?a51:0);
  a45=(!a45);
  a46=3.;
  a45=(a45?a46:0);
  a51=(a51+a45);
  a51=(a49?a51:0);
  a49=(!a49);
  a49=(a49?a35:0);
  a51=(a51+a49);
  a09=(a09?a51:0);
  a36=(a36?a21:0);
  a09=(a09+a36);
  if (res[4]!=0) res[4][0]=a09;
  if (res[5]!=0) res[5][0]=a29;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f108(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_grip_limit_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_grip_limit_C_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f109(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f109(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_grip_limit_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_grip_limit_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_grip_limit_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_grip_limit_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_grip_limit_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_grip_limit_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_grip_limit_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_grip_limit_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_grip_limit_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_grip_limit_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 53;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_grip_limit_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 53*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_grip_limit_C_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f110(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f108(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f110(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_grip_limit_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_grip_limit_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_grip_limit_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_grip_limit_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_grip_limit_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_grip_limit_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_grip_limit_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_grip_limit_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_grip_limit_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_grip_limit_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 53;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_grip_limit_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 53*sizeof(casadi_real);
  return 0;
}

/* min_preload_grip_limit_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[22]) */
static int casadi_f111(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a01);
  a06=(a03*a06);
  a06=(a05-a06);
  a04=atan2(a04,a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][5] : 0;
  a09=sin(a08);
  a09=(a09*a07);
  a09=(-a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=cos(a08);
  a11=(a07*a11);
  a11=(a10-a11);
  a09=atan2(a09,a11);
  a11=(a09-a08);
  a11=sin(a11);
  a11=(a07*a11);
  a06=casadi_sq(a06);
  a02=casadi_sq(a02);
  a12=casadi_sq(a03);
  a02=(a02*a12);
  a06=(a06+a02);
  a06=sqrt(a06);
  a11=(a11/a06);
  a06=asin(a11);
  a04=(a04-a06);
  a06=-3.1415926535897931e+00;
  a04=(a04+a06);
  a02=(a04+a01);
  a12=cos(a02);
  a13=(a12*a03);
  if (res[0]!=0) res[0][1]=a13;
  a14=cos(a04);
  a14=(a05*a14);
  if (res[0]!=0) res[0][2]=a14;
  a15=(-a09);
  a15=sin(a15);
  a15=(a10*a15);
  a15=(a00+a15);
  if (res[0]!=0) res[0][3]=a15;
  a04=(-a04);
  a04=sin(a04);
  a04=(a05*a04);
  if (res[0]!=0) res[0][4]=a04;
  a02=(-a02);
  a02=sin(a02);
  a04=(a02*a03);
  if (res[0]!=0) res[0][5]=a04;
  a04=(a08-a09);
  a15=cos(a04);
  a16=(a15*a07);
  if (res[0]!=0) res[0][6]=a16;
  a02=(a02*a03);
  if (res[0]!=0) res[0][7]=a02;
  a09=cos(a09);
  a02=(a09*a10);
  if (res[0]!=0) res[0][8]=a02;
  if (res[0]!=0) res[0][9]=a15;
  a04=sin(a04);
  a04=(a07*a04);
  a04=(a00+a04);
  if (res[0]!=0) res[0][10]=a04;
  a04=1.;
  a17=arg[5]? arg[5][0] : 0;
  a18=0.;
  a19=(a17==a18);
  a19=(a04&&a19);
  if (res[0]!=0) res[0][11]=a19;
  a19=arg[1]? arg[1][0] : 0;
  a20=arg[1]? arg[1][2] : 0;
  a20=(a19*a20);
  a21=arg[1]? arg[1][1] : 0;
  a14=(a14-a13);
  a14=(a21*a14);
  a20=(a20+a14);
  a12=(a12*a19);
  a12=(a12*a03);
  a20=(a20-a12);
  if (res[0]!=0) res[0][12]=a20;
  a12=(a02-a16);
  if (res[0]!=0) res[0][13]=a12;
  a02=(a02*a00);
  if (res[0]!=0) res[0][14]=a02;
  a16=(a16*a00);
  if (res[0]!=0) res[0][15]=a16;
  a16=3.;
  a16=(a16*a21);
  a19=(a19+a16);
  if (res[0]!=0) res[0][16]=a19;
  a19=(a15*a21);
  a19=(a19*a07);
  a09=(a09*a21);
  a09=(a09*a10);
  a19=(a19+a09);
  if (res[0]!=0) res[0][17]=a19;
  a15=(a15*a20);
  if (res[0]!=0) res[0][18]=a15;
  a17=(a17==a18);
  if (res[0]!=0) res[0][19]=a17;
  a11=casadi_fabs(a11);
  a11=(a11<=a04);
  a11=(!a11);
  a17=2.;
  a11=(a11?a17:0);
  if (res[0]!=0) res[0][20]=a11;
  a11=256.;
  a17=arg[2]? arg[2][0] : 0;
  a17=(a17==a18);
  a18=(a17?a04:0);
  a17=(!a17);
  a06=(a01+a06);
  a15=sin(a08);
  a15=(a15*a07);
  a15=(-a15);
  a20=cos(a08);
  a20=(a07*a20);
  a10=(a10-a20);
  a15=atan2(a15,a10);
  a08=(a15-a08);
  a08=sin(a08);
  a07=(a07*a08);
  a08=cos(a01);
  a08=(a03*a08);
  a05=(a05-a08);
  a08=casadi_sq(a05);
  a01=sin(a01);
  a10=casadi_sq(a01);
  a20=casadi_sq(a03);
  a10=(a10*a20);
  a08=(a08+a10);
  a08=sqrt(a08);
  a07=(a07/a08);
  a07=asin(a07);
  a01=(a01*a03);
  a01=atan2(a01,a05);
  a07=(a07-a01);
  a06=(a06-a07);
  a06=(a06-a15);
  a06=casadi_fabs(a06);
  a15=casadi_inf;
  a06=(a06<a15);
  a06=(a06?a04:0);
  a17=(a17?a06:0);
  a18=(a18+a17);
  a04=(a04-a18);
  a11=(a11*a04);
  if (res[0]!=0) res[0][21]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f111(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_grip_limit_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_C_rocker_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_grip_limit_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_grip_limit_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_grip_limit_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_grip_limit_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_grip_limit_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_static_limit_C_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f112(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61;
  a00=arg[0]? arg[0][14] : 0;
  a01=1.;
  a02=arg[0]? arg[0][13] : 0;
  a03=0.;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a05=(a04-a05);
  a08=(a05/a04);
  a09=arg[0]? arg[0][0] : 0;
  a10=(a08*a09);
  a11=arg[0]? arg[0][1] : 0;
  a10=(a10*a11);
  a10=(-a10);
  a10=(a07?a10:0);
  a12=(a07?a05:0);
  a13=arg[0]? arg[0][2] : 0;
  a12=(a12+a13);
  a14=arg[0]? arg[0][3] : 0;
  a12=(a12-a14);
  a14=(a08*a12);
  a14=(-a14);
  a14=(a07?a14:0);
  a06=(a06?a01:0);
  a15=casadi_sq(a05);
  a16=arg[0]? arg[0][4] : 0;
  a15=(a15/a16);
  a15=(a01-a15);
  a15=sqrt(a15);
  a15=(a07?a15:0);
  a06=(a06+a15);
  a15=(a06*a04);
  a16=arg[0]? arg[0][5] : 0;
  a17=(a15+a16);
  a18=arg[0]? arg[0][6] : 0;
  a17=(a17-a18);
  a19=(a06*a17);
  a14=(a14-a19);
  a19=(a01+a14);
  a20=arg[0]? arg[0][7] : 0;
  a21=(a06*a20);
  a22=arg[0]? arg[0][8] : 0;
  a17=(a08*a17);
  a17=(a07?a17:0);
  a12=(a06*a12);
  a17=(a17-a12);
  a17=(a08*a17);
  a12=(a22*a17);
  a12=(a07?a12:0);
  a12=(a21+a12);
  a19=(a19*a12);
  a12=(a06*a22);
  a23=arg[0]? arg[0][9] : 0;
  a24=(a08*a23);
  a25=arg[1]? arg[1][1] : 0;
  a24=(a24*a25);
  a24=(a07?a24:0);
  a24=(a14+a24);
  a24=(a12*a24);
  a19=(a19-a24);
  a14=(a22*a14);
  a14=(a20+a14);
  a17=(a17*a14);
  a17=(-a17);
  a17=(a07?a17:0);
  a19=(a19+a17);
  a17=(a06*a23);
  a17=(a17*a25);
  a14=-1.;
  a24=(a08*a22);
  a26=(a07?a24:0);
  a26=(a14+a26);
  a17=(a17*a26);
  a19=(a19+a17);
  a17=(a10/a19);
  a26=arg[9]? arg[9][0] : 0;
  a27=(a17*a26);
  a28=(a06*a11);
  a29=(a28*a09);
  a30=(a29/a19);
  a27=(a27+a30);
  a31=arg[0]? arg[0][10] : 0;
  a32=(a08*a20);
  a33=(a31*a32);
  a34=(a13*a24);
  a33=(a33+a34);
  a34=casadi_sq(a08);
  a35=arg[0]? arg[0][11] : 0;
  a36=(a34*a35);
  a36=(a07?a36:0);
  a33=(a33+a36);
  a33=(a07?a33:0);
  a36=casadi_sq(a06);
  a35=(a35*a36);
  a33=(a33+a35);
  a35=(a12*a16);
  a33=(a33+a35);
  a35=(a21*a18);
  a33=(a33+a35);
  a35=(a31*a24);
  a35=(-a35);
  a35=(a07?a35:0);
  a33=(a33+a35);
  a35=(a13*a32);
  a35=(-a35);
  a35=(a07?a35:0);
  a33=(a33+a35);
  a35=arg[0]? arg[0][12] : 0;
  a37=(a34*a35);
  a37=(-a37);
  a37=(a07?a37:0);
  a37=(a07?a37:0);
  a33=(a33+a37);
  a37=(a12*a18);
  a33=(a33-a37);
  a35=(a35*a36);
  a33=(a33-a35);
  a35=(a21*a16);
  a33=(a33-a35);
  a35=(a33/a19);
  a37=(a35*a26);
  a38=(a31*a21);
  a39=(a13*a12);
  a38=(a38+a39);
  a39=(a24*a18);
  a39=(a07?a39:0);
  a38=(a38+a39);
  a39=(a32*a16);
  a39=(a07?a39:0);
  a38=(a38+a39);
  a12=(a31*a12);
  a38=(a38-a12);
  a21=(a13*a21);
  a38=(a38-a21);
  a24=(a24*a16);
  a24=(-a24);
  a24=(a07?a24:0);
  a38=(a38+a24);
  a32=(a32*a18);
  a32=(-a32);
  a32=(a07?a32:0);
  a38=(a38+a32);
  a32=(a38/a19);
  a37=(a37-a32);
  a24=arg[4]? arg[4][0] : 0;
  a21=arg[5]? arg[5][0] : 0;
  a12=arg[8]? arg[8][0] : 0;
  a39=(a21*a12);
  a39=(a24+a39);
  a40=(a37*a39);
  a41=arg[5]? arg[5][1] : 0;
  a42=(a41*a12);
  a42=(a24+a42);
  a43=(a37*a42);
  a40=(a40+a43);
  a27=(a27+a40);
  a40=(a03<=a27);
  a40=(a40&&a01);
  a02=(a02&&a40);
  a40=(!a02);
  a43=(a01&&a40);
  a44=9.9999999999999998e-13;
  a45=(a28/a19);
  a11=(a11*a08);
  a11=(-a11);
  a11=(a07?a11:0);
  a46=(a11/a19);
  a26=(a46*a26);
  a26=(a45+a26);
  a47=casadi_fabs(a26);
  a47=casadi_fmax(a01,a47);
  a48=casadi_fabs(a37);
  a47=casadi_fmax(a47,a48);
  a44=(a44*a47);
  a47=arg[5]? arg[5][3] : 0;
  a48=(a12*a47);
  a49=(a37*a48);
  a50=arg[5]? arg[5][4] : 0;
  a51=(a12*a50);
  a37=(a37*a51);
  a49=(a49+a37);
  a26=(a26+a49);
  a49=casadi_fabs(a26);
  a44=(a44<a49);
  a44=(a01&&a44);
  a43=(a43&&a44);
  a43=(a43&&a01);
  a49=(a03<a26);
  a49=(!a49);
  a49=(a43&&a49);
  a37=(!a49);
  a43=(a43&&a37);
  a27=(a27/a26);
  a52=(-a27);
  a52=(a44?a52:0);
  a52=(a43?a52:0);
  a53=(a52<a03);
  a00=(a00&&a53);
  a00=(!a00);
  a52=(a00?a52:0);
  a53=arg[0]? arg[0][20] : 0;
  a54=128.;
  a55=(a19!=a03);
  a56=casadi_fabs(a19);
  a57=casadi_inf;
  a56=(a56<a57);
  a38=casadi_fabs(a38);
  a38=(a38<a57);
  a33=casadi_fabs(a33);
  a33=(a33<a57);
  a15=(a15*a34);
  a58=(a34*a16);
  a15=(a15+a58);
  a15=(a07?a15:0);
  a15=(a07?a15:0);
  a16=(a36*a16);
  a15=(a15+a16);
  a06=(a06*a36);
  a06=(a04*a06);
  a15=(a15+a06);
  a06=(a34*a18);
  a06=(-a06);
  a06=(a07?a06:0);
  a06=(a07?a06:0);
  a15=(a15+a06);
  a18=(a36*a18);
  a15=(a15-a18);
  a18=arg[0]? arg[0][15] : 0;
  a18=(a15*a18);
  a05=(a05*a36);
  a06=(a13*a34);
  a06=(a07?a06:0);
  a05=(a05+a06);
  a05=(a07?a05:0);
  a13=(a13*a36);
  a05=(a05+a13);
  a08=(a08*a34);
  a04=(a04*a08);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a05=(a05+a04);
  a04=(a31*a34);
  a04=(-a04);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a05=(a05+a04);
  a31=(a31*a36);
  a05=(a05-a31);
  a31=(a22*a05);
  a04=(a18+a31);
  a08=casadi_fabs(a04);
  a08=(a08<a57);
  a05=(a20*a05);
  a18=(a18+a05);
  a13=casadi_fabs(a18);
  a13=(a13<a57);
  a06=arg[0]? arg[0][16] : 0;
  a06=(a15*a06);
  a31=(a06+a31);
  a16=casadi_fabs(a31);
  a16=(a16<a57);
  a06=(a06+a05);
  a05=casadi_fabs(a06);
  a05=(a05<a57);
  a28=casadi_fabs(a28);
  a28=(a28<a57);
  a11=casadi_fabs(a11);
  a11=(a11<a57);
  a34=(a07?a34:0);
  a07=(a07?a34:0);
  a07=(a07+a36);
  a36=(a22*a07);
  a34=(a15+a36);
  a58=casadi_fabs(a34);
  a58=(a58<a57);
  a23=(a07*a23);
  a23=(a25*a23);
  a23=(a15+a23);
  a59=casadi_fabs(a23);
  a59=(a59<a57);
  a29=casadi_fabs(a29);
  a29=(a29<a57);
  a10=casadi_fabs(a10);
  a10=(a10<a57);
  a60=arg[0]? arg[0][17] : 0;
  a60=(a15*a60);
  a22=(a60*a22);
  a61=arg[0]? arg[0][18] : 0;
  a15=(a15*a61);
  a22=(a22-a15);
  a36=(a36*a09);
  a22=(a22+a36);
  a36=casadi_fabs(a22);
  a36=(a36<a57);
  a20=(a20*a60);
  a15=(a15-a20);
  a20=arg[0]? arg[0][19] : 0;
  a20=(a20*a07);
  a20=(a20*a25);
  a15=(a15-a20);
  a20=casadi_fabs(a15);
  a20=(a20<a57);
  a20=(a20?a01:0);
  a36=(a36?a20:0);
  a10=(a10?a36:0);
  a29=(a29?a10:0);
  a59=(a59?a29:0);
  a58=(a58?a59:0);
  a11=(a11?a58:0);
  a28=(a28?a11:0);
  a05=(a05?a28:0);
  a16=(a16?a05:0);
  a16=(a33?a16:0);
  a16=(a38?a16:0);
  a13=(a13?a16:0);
  a08=(a08?a13:0);
  a33=(a33?a08:0);
  a38=(a38?a33:0);
  a56=(a56?a38:0);
  a55=(a55?a56:0);
  a55=(a01-a55);
  a54=(a54*a55);
  a53=(a53+a54);
  a54=arg[0]? arg[0][21] : 0;
  a53=(a53+a54);
  a54=(a53==a03);
  a55=(!a54);
  a56=casadi_nan;
  a56=(a55?a56:0);
  a52=(a52+a56);
  if (res[0]!=0) res[0][0]=a52;
  a48=(a48*a27);
  a48=(-a48);
  a48=(a44?a48:0);
  a48=(a39+a48);
  a48=(a43?a48:0);
  a52=(!a43);
  a39=(a02?a39:0);
  a39=(a52?a39:0);
  a48=(a48+a39);
  a39=(a48+a56);
  if (res[0]!=0) res[0][1]=a39;
  a51=(a51*a27);
  a51=(-a51);
  a51=(a44?a51:0);
  a51=(a42+a51);
  a51=(a43?a51:0);
  a02=(a02?a42:0);
  a02=(a52?a02:0);
  a51=(a51+a02);
  a02=(a51+a56);
  if (res[0]!=0) res[0][2]=a02;
  a15=(a15/a19);
  a06=(a06/a19);
  a06=(a06*a48);
  a23=(a23/a19);
  a23=(a23*a27);
  a23=(-a23);
  a23=(a44?a23:0);
  a23=(a43?a23:0);
  a23=(a00?a23:0);
  a06=(a06-a23);
  a18=(a18/a19);
  a18=(a18*a51);
  a06=(a06+a18);
  a15=(a15+a06);
  a06=(a15+a56);
  if (res[1]!=0) res[1][0]=a06;
  a22=(a22/a19);
  a34=(a34/a19);
  a34=(a34*a27);
  a34=(-a34);
  a34=(a44?a34:0);
  a34=(a43?a34:0);
  a34=(a00?a34:0);
  a31=(a31/a19);
  a31=(a31*a48);
  a34=(a34-a31);
  a04=(a04/a19);
  a04=(a04*a51);
  a34=(a34-a04);
  a22=(a22+a34);
  a34=(a22+a56);
  if (res[1]!=0) res[1][1]=a34;
  a46=(a46*a27);
  a46=(-a46);
  a46=(a44?a46:0);
  a46=(a43?a46:0);
  a46=(a00?a46:0);
  a34=(a35*a48);
  a46=(a46+a34);
  a35=(a35*a51);
  a46=(a46+a35);
  a17=(a17+a46);
  a46=(a17+a56);
  if (res[1]!=0) res[1][2]=a46;
  a46=(a32*a48);
  a45=(a45*a27);
  a45=(-a45);
  a45=(a44?a45:0);
  a45=(a43?a45:0);
  a45=(a00?a45:0);
  a46=(a46-a45);
  a32=(a32*a51);
  a46=(a46+a32);
  a46=(a46-a30);
  a30=(a46+a56);
  if (res[1]!=0) res[1][3]=a30;
  a47=(a47*a27);
  a47=(-a47);
  a47=(a44?a47:0);
  a47=(a43?a47:0);
  a47=(a00?a47:0);
  a21=(a21+a47);
  a47=(a21+a56);
  if (res[2]!=0) res[2][0]=a47;
  a50=(a50*a27);
  a50=(-a50);
  a50=(a44?a50:0);
  a50=(a43?a50:0);
  a50=(a00?a50:0);
  a41=(a41+a50);
  a50=(a41+a56);
  if (res[2]!=0) res[2][1]=a50;
  a50=arg[5]? arg[5][2] : 0;
  a47=arg[5]? arg[5][5] : 0;
  a47=(a47*a27);
  a47=(-a47);
  a44=(a44?a47:0);
  a43=(a43?a44:0);
  a00=(a00?a43:0);
  a50=(a50+a00);
  a56=(a50+a56);
  if (res[2]!=0) res[2][2]=a56;
  a26=(a49?a26:0);
  if (res[3]!=0) res[3][0]=a26;
  a49=(a49?a01:0);
  a01=2.;
  a40=(a40?a01:0);
  a52=(a52?a40:0);
  a37=(a37?a52:0);
  a49=(a49+a37);
  a37=(a49==a03);
  a21=(a03<a21);
  a41=(a03<a41);
  a21=(a21&&a41);
  a50=(a03<a50);
  a21=(a21&&a50);
  a50=-1.0000000000000001e-09;
  a41=(a50<=a48);
  a52=(a50<=a15);
  a15=(a12*a15);
  a15=(a24+a15);
  a40=1.0000000000000001e-09;
  a15=(a15+a40);
  a48=(a48<=a15);
  a15=(a50<=a51);
  a01=(a50<=a22);
  a12=(a12*a22);
  a24=(a24+a12);
  a24=(a24+a40);
  a51=(a51<=a24);
  a03=(a03<a17);
  a50=(a50<=a46);
  a50=(!a50);
  a46=8.;
  a50=(a50?a46:0);
  a50=(a03?a50:0);
  a03=(!a03);
  a46=7.;
  a03=(a03?a46:0);
  a50=(a50+a03);
  a50=(a51?a50:0);
  a51=(!a51);
  a03=6.;
  a51=(a51?a03:0);
  a50=(a50+a51);
  a50=(a01?a50:0);
  a01=(!a01);
  a51=5.;
  a01=(a01?a51:0);
  a50=(a50+a01);
  a50=(a15?a50:0);
  a15=(!a15);
  a01=4.;
  a15=(a15?a01:0);
  a50=(a50+a15);
  a50=(a48?a50:0);
  a48=(!a48);
  a48=(a48?a03:0);
  a50=(a50+a48);
  a50=(a52?a50:0);
  a52=(!a52);
  a52=(a52?a51:0);
  a50=(a50+a52);
  a50=(a41?a50:0);
  a41=(!a41);
  a41=(a41?a01:0);
  a50=(a50+a41);
  a50=(a21?a50:0);
  a21=(!a21);
  a41=3.;
  a21=(a21?a41:0);
  a50=(a50+a21);
  a50=(a37?a50:0);
  a37=(!a37);
  a37=(a37?a49:0);
  a50=(a50+a37);
  a54=(a54?a50:0);
  a55=(a55?a14:0);
  a54=(a54+a55);
  if (res[4]!=0) res[4][0]=a54;
  if (res[5]!=0) res[5][0]=a53;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f112(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_static_limit_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_static_limit_C_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f113(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f113(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_static_limit_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_static_limit_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_static_limit_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_static_limit_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_static_limit_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_static_limit_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_static_limit_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_static_limit_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_static_limit_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_static_limit_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 62;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_static_limit_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 62*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_static_limit_C_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f114(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f112(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f114(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_static_limit_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_static_limit_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_static_limit_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_static_limit_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_static_limit_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_static_limit_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_static_limit_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_static_limit_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_static_limit_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_static_limit_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 62;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_static_limit_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 62*sizeof(casadi_real);
  return 0;
}

/* min_preload_static_limit_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[22]) */
static int casadi_f115(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[1]? arg[1][0] : 0;
  a01=arg[1]? arg[1][2] : 0;
  a01=(a00*a01);
  a02=arg[1]? arg[1][1] : 0;
  a03=arg[0]? arg[0][2] : 0;
  a04=arg[0]? arg[0][6] : 0;
  a05=sin(a04);
  a06=arg[0]? arg[0][3] : 0;
  a07=(a05*a06);
  a08=cos(a04);
  a08=(a06*a08);
  a08=(a03-a08);
  a07=atan2(a07,a08);
  a09=arg[0]? arg[0][1] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a11=sin(a10);
  a11=(a11*a09);
  a11=(-a11);
  a12=arg[0]? arg[0][0] : 0;
  a13=cos(a10);
  a13=(a09*a13);
  a13=(a12-a13);
  a11=atan2(a11,a13);
  a13=(a11-a10);
  a13=sin(a13);
  a13=(a09*a13);
  a08=casadi_sq(a08);
  a05=casadi_sq(a05);
  a14=casadi_sq(a06);
  a05=(a05*a14);
  a08=(a08+a05);
  a08=sqrt(a08);
  a13=(a13/a08);
  a08=asin(a13);
  a07=(a07-a08);
  a08=-3.1415926535897931e+00;
  a07=(a07+a08);
  a05=cos(a07);
  a05=(a03*a05);
  a14=(a07+a04);
  a15=cos(a14);
  a16=(a15*a06);
  a17=(a05-a16);
  a17=(a02*a17);
  a01=(a01+a17);
  a15=(a15*a00);
  a15=(a15*a06);
  a01=(a01-a15);
  if (res[0]!=0) res[0][0]=a01;
  a15=cos(a11);
  a17=(a15*a12);
  a18=(a10-a11);
  a19=cos(a18);
  a20=(a19*a09);
  a21=(a17-a20);
  if (res[0]!=0) res[0][1]=a21;
  a07=(-a07);
  a07=sin(a07);
  a07=(a03*a07);
  if (res[0]!=0) res[0][2]=a07;
  a14=(-a14);
  a14=sin(a14);
  a07=(a14*a06);
  if (res[0]!=0) res[0][3]=a07;
  a07=arg[0]? arg[0][4] : 0;
  a21=casadi_sq(a07);
  if (res[0]!=0) res[0][4]=a21;
  if (res[0]!=0) res[0][5]=a16;
  if (res[0]!=0) res[0][6]=a05;
  if (res[0]!=0) res[0][7]=a20;
  if (res[0]!=0) res[0][8]=a17;
  if (res[0]!=0) res[0][9]=a19;
  a14=(a14*a06);
  if (res[0]!=0) res[0][10]=a14;
  a17=(a17*a07);
  if (res[0]!=0) res[0][11]=a17;
  a20=(a20*a07);
  if (res[0]!=0) res[0][12]=a20;
  a20=1.;
  a17=arg[5]? arg[5][0] : 0;
  a14=0.;
  a05=(a17==a14);
  a05=(a20&&a05);
  a05=(a05&&a20);
  if (res[0]!=0) res[0][13]=a05;
  a17=(a17==a14);
  if (res[0]!=0) res[0][14]=a17;
  a18=sin(a18);
  a18=(a09*a18);
  a18=(a07+a18);
  if (res[0]!=0) res[0][15]=a18;
  a11=(-a11);
  a11=sin(a11);
  a11=(a12*a11);
  a07=(a07+a11);
  if (res[0]!=0) res[0][16]=a07;
  a07=3.;
  a07=(a07*a02);
  a00=(a00+a07);
  if (res[0]!=0) res[0][17]=a00;
  a00=(a19*a02);
  a00=(a00*a09);
  a15=(a15*a02);
  a15=(a15*a12);
  a00=(a00+a15);
  if (res[0]!=0) res[0][18]=a00;
  a19=(a19*a01);
  if (res[0]!=0) res[0][19]=a19;
  a13=casadi_fabs(a13);
  a13=(a13<=a20);
  a13=(!a13);
  a19=2.;
  a13=(a13?a19:0);
  if (res[0]!=0) res[0][20]=a13;
  a13=256.;
  a19=arg[2]? arg[2][0] : 0;
  a19=(a19==a14);
  a14=(a19?a20:0);
  a19=(!a19);
  a08=(a04+a08);
  a01=sin(a10);
  a01=(a01*a09);
  a01=(-a01);
  a00=cos(a10);
  a00=(a09*a00);
  a12=(a12-a00);
  a01=atan2(a01,a12);
  a10=(a01-a10);
  a10=sin(a10);
  a09=(a09*a10);
  a10=cos(a04);
  a10=(a06*a10);
  a03=(a03-a10);
  a10=casadi_sq(a03);
  a04=sin(a04);
  a12=casadi_sq(a04);
  a00=casadi_sq(a06);
  a12=(a12*a00);
  a10=(a10+a12);
  a10=sqrt(a10);
  a09=(a09/a10);
  a09=asin(a09);
  a04=(a04*a06);
  a04=atan2(a04,a03);
  a09=(a09-a04);
  a08=(a08-a09);
  a08=(a08-a01);
  a08=casadi_fabs(a08);
  a01=casadi_inf;
  a08=(a08<a01);
  a08=(a08?a20:0);
  a19=(a19?a08:0);
  a14=(a14+a19);
  a20=(a20-a14);
  a13=(a13*a20);
  if (res[0]!=0) res[0][21]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f115(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_static_limit_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_C_rocker_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_static_limit_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_static_limit_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_static_limit_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_static_limit_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_static_limit_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_equal_C_rocker_forward:(c[23],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f116(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60;
  a00=arg[0]? arg[0][20] : 0;
  a01=1.;
  a02=arg[0]? arg[0][11] : 0;
  a03=1.0000000000000000e-14;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a06=(a06?a01:0);
  a05=(a04-a05);
  a08=casadi_sq(a05);
  a09=arg[0]? arg[0][0] : 0;
  a08=(a08/a09);
  a08=(a01-a08);
  a08=sqrt(a08);
  a08=(a07?a08:0);
  a06=(a06+a08);
  a08=(a06*a04);
  a09=(a05/a04);
  a10=casadi_sq(a09);
  a11=(a08*a10);
  a12=arg[0]? arg[0][1] : 0;
  a13=(a10*a12);
  a11=(a11+a13);
  a11=(a07?a11:0);
  a11=(a07?a11:0);
  a13=casadi_sq(a06);
  a14=(a13*a12);
  a11=(a11+a14);
  a14=(a06*a13);
  a14=(a04*a14);
  a11=(a11+a14);
  a14=arg[0]? arg[0][2] : 0;
  a15=(a10*a14);
  a15=(-a15);
  a15=(a07?a15:0);
  a15=(a07?a15:0);
  a11=(a11+a15);
  a15=(a13*a14);
  a11=(a11-a15);
  a15=arg[0]? arg[0][3] : 0;
  a15=(a11*a15);
  a16=arg[0]? arg[0][6] : 0;
  a17=(a05*a13);
  a18=arg[0]? arg[0][4] : 0;
  a19=(a18*a10);
  a19=(a07?a19:0);
  a17=(a17+a19);
  a17=(a07?a17:0);
  a19=(a18*a13);
  a17=(a17+a19);
  a19=(a09*a10);
  a04=(a04*a19);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a17=(a17+a04);
  a04=arg[0]? arg[0][5] : 0;
  a19=(a04*a10);
  a19=(-a19);
  a19=(a07?a19:0);
  a19=(a07?a19:0);
  a17=(a17+a19);
  a19=(a04*a13);
  a17=(a17-a19);
  a19=(a16*a17);
  a20=(a15+a19);
  a05=(a07?a05:0);
  a05=(a05+a18);
  a21=arg[0]? arg[0][7] : 0;
  a05=(a05-a21);
  a21=(a09*a05);
  a21=(-a21);
  a21=(a07?a21:0);
  a08=(a08+a12);
  a08=(a08-a14);
  a22=(a06*a08);
  a21=(a21-a22);
  a22=(a01+a21);
  a23=(a06*a16);
  a24=arg[0]? arg[0][8] : 0;
  a08=(a09*a08);
  a08=(a07?a08:0);
  a05=(a06*a05);
  a08=(a08-a05);
  a08=(a09*a08);
  a05=(a24*a08);
  a05=(a07?a05:0);
  a05=(a23+a05);
  a22=(a22*a05);
  a05=(a06*a24);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a09*a25);
  a27=arg[1]? arg[1][1] : 0;
  a26=(a26*a27);
  a26=(a07?a26:0);
  a26=(a21+a26);
  a26=(a05*a26);
  a22=(a22-a26);
  a21=(a24*a21);
  a21=(a16+a21);
  a08=(a08*a21);
  a08=(-a08);
  a08=(a07?a08:0);
  a22=(a22+a08);
  a08=(a06*a25);
  a08=(a08*a27);
  a21=-1.;
  a26=(a09*a24);
  a28=(a07?a26:0);
  a28=(a21+a28);
  a08=(a08*a28);
  a22=(a22+a08);
  a08=(a20/a22);
  a28=arg[8]? arg[8][0] : 0;
  a29=(a08*a28);
  a30=arg[0]? arg[0][10] : 0;
  a30=(a11*a30);
  a19=(a30+a19);
  a31=(a19/a22);
  a32=(a31*a28);
  a32=(a32+a21);
  a33=(a29+a32);
  a34=casadi_fabs(a33);
  a34=(a03<a34);
  a02=(a02&&a34);
  a35=0.;
  a36=arg[0]? arg[0][12] : 0;
  a37=(a09*a36);
  a38=arg[0]? arg[0][13] : 0;
  a37=(a37*a38);
  a37=(-a37);
  a37=(a07?a37:0);
  a39=(a37/a22);
  a40=arg[9]? arg[9][0] : 0;
  a41=(a39*a40);
  a06=(a06*a38);
  a42=(a06*a36);
  a43=(a42/a22);
  a41=(a41+a43);
  a44=(a09*a16);
  a45=(a04*a44);
  a46=(a18*a26);
  a45=(a45+a46);
  a46=arg[0]? arg[0][14] : 0;
  a47=(a10*a46);
  a47=(a07?a47:0);
  a45=(a45+a47);
  a45=(a07?a45:0);
  a46=(a46*a13);
  a45=(a45+a46);
  a46=(a05*a12);
  a45=(a45+a46);
  a46=(a23*a14);
  a45=(a45+a46);
  a46=(a04*a26);
  a46=(-a46);
  a46=(a07?a46:0);
  a45=(a45+a46);
  a46=(a18*a44);
  a46=(-a46);
  a46=(a07?a46:0);
  a45=(a45+a46);
  a46=arg[0]? arg[0][15] : 0;
  a47=(a10*a46);
  a47=(-a47);
  a47=(a07?a47:0);
  a47=(a07?a47:0);
  a45=(a45+a47);
  a47=(a05*a14);
  a45=(a45-a47);
  a46=(a46*a13);
  a45=(a45-a46);
  a46=(a23*a12);
  a45=(a45-a46);
  a46=(a45/a22);
  a47=(a46*a40);
  a48=(a04*a23);
  a49=(a18*a05);
  a48=(a48+a49);
  a49=(a26*a14);
  a49=(a07?a49:0);
  a48=(a48+a49);
  a49=(a44*a12);
  a49=(a07?a49:0);
  a48=(a48+a49);
  a04=(a04*a05);
  a48=(a48-a04);
  a18=(a18*a23);
  a48=(a48-a18);
  a26=(a26*a12);
  a26=(-a26);
  a26=(a07?a26:0);
  a48=(a48+a26);
  a44=(a44*a14);
  a44=(-a44);
  a44=(a07?a44:0);
  a48=(a48+a44);
  a44=(a48/a22);
  a47=(a47-a44);
  a14=arg[4]? arg[4][0] : 0;
  a26=arg[0]? arg[0][16] : 0;
  a26=(a11*a26);
  a12=arg[0]? arg[0][17] : 0;
  a12=(a11*a12);
  a16=(a16*a12);
  a16=(a26-a16);
  a18=arg[0]? arg[0][18] : 0;
  a10=(a07?a10:0);
  a10=(a07?a10:0);
  a10=(a10+a13);
  a18=(a18*a10);
  a18=(a18*a27);
  a16=(a16-a18);
  a18=(a16/a22);
  a13=(a18*a28);
  a13=(a14+a13);
  a23=(a13/a33);
  a04=(a47*a23);
  a04=(2.*a04);
  a04=(-a04);
  a04=(a34?a04:0);
  a04=(a41+a04);
  a05=(a35<=a04);
  a49=-1.0000000000000001e-09;
  a12=(a12*a24);
  a12=(a12-a26);
  a26=(a24*a10);
  a36=(a26*a36);
  a12=(a12+a36);
  a36=(a12/a22);
  a50=(a36*a28);
  a50=(a14+a50);
  a24=(a24*a17);
  a30=(a30+a24);
  a17=(a30/a22);
  a51=(a17*a28);
  a52=(a51*a23);
  a15=(a15+a24);
  a24=(a15/a22);
  a53=(a24*a28);
  a53=(a21-a53);
  a54=(a53*a23);
  a52=(a52-a54);
  a52=(a34?a52:0);
  a52=(a50+a52);
  a52=(a49<=a52);
  a05=(a05&&a52);
  a02=(a02&&a05);
  a05=(!a02);
  a52=(a01&&a05);
  a54=9.9999999999999998e-13;
  a55=(a06/a22);
  a38=(a38*a09);
  a38=(-a38);
  a07=(a07?a38:0);
  a38=(a07/a22);
  a40=(a38*a40);
  a40=(a55+a40);
  a09=casadi_fabs(a40);
  a09=casadi_fmax(a01,a09);
  a56=casadi_fabs(a47);
  a09=casadi_fmax(a09,a56);
  a54=(a54*a09);
  a10=(a10*a25);
  a27=(a27*a10);
  a27=(a11+a27);
  a10=(a27/a22);
  a25=(a10*a28);
  a33=(a25/a33);
  a09=(a47*a33);
  a09=(2.*a09);
  a09=(a34?a09:0);
  a09=(a40+a09);
  a56=casadi_fabs(a09);
  a56=(a54<a56);
  a56=(a34&&a56);
  a57=(a52&&a56);
  a11=(a11+a26);
  a26=(a11/a22);
  a58=(a26*a28);
  a04=(a04/a09);
  a59=(a58*a04);
  a59=(-a59);
  a59=(a56?a59:0);
  a23=(-a23);
  a23=(a34?a23:0);
  a33=(a33*a04);
  a33=(-a33);
  a34=(a34?a33:0);
  a34=(a56?a34:0);
  a34=(a23+a34);
  a33=(a51*a34);
  a59=(a59-a33);
  a33=(a53*a34);
  a59=(a59+a33);
  a59=(a50+a59);
  a59=(a49<=a59);
  a57=(a57&&a59);
  a59=(!a57);
  a52=(a52&&a59);
  a59=arg[0]? arg[0][19] : 0;
  a59=(a52&&a59);
  a53=(a53-a51);
  a51=casadi_fabs(a53);
  a03=(a03<a51);
  a59=(a59&&a03);
  a50=(a50/a53);
  a51=(a47*a50);
  a51=(2.*a51);
  a51=(-a51);
  a51=(a03?a51:0);
  a41=(a41+a51);
  a51=(a35<=a41);
  a33=(a32*a50);
  a60=(a29*a50);
  a33=(a33+a60);
  a33=(-a33);
  a33=(a03?a33:0);
  a33=(a13+a33);
  a33=(a49<=a33);
  a51=(a51&&a33);
  a59=(a59&&a51);
  a51=(!a59);
  a52=(a52&&a51);
  a58=(a58/a53);
  a47=(a47*a58);
  a47=(2.*a47);
  a47=(-a47);
  a47=(a03?a47:0);
  a40=(a40+a47);
  a47=casadi_fabs(a40);
  a54=(a54<a47);
  a54=(a03&&a54);
  a52=(a52&&a54);
  a41=(a41/a40);
  a25=(a25*a41);
  a25=(a54?a25:0);
  a50=(-a50);
  a50=(a03?a50:0);
  a58=(a58*a41);
  a03=(a03?a58:0);
  a03=(a54?a03:0);
  a03=(a50+a03);
  a32=(a32*a03);
  a25=(a25+a32);
  a29=(a29*a03);
  a25=(a25+a29);
  a13=(a13+a25);
  a13=(a49<=a13);
  a52=(a52&&a13);
  a13=(a35<a40);
  a13=(!a13);
  a13=(a52&&a13);
  a25=(!a13);
  a52=(a52&&a25);
  a41=(-a41);
  a54=(a54?a41:0);
  a54=(a52?a54:0);
  a41=(!a52);
  a29=(a35<a09);
  a29=(!a29);
  a29=(a57&&a29);
  a32=(!a29);
  a57=(a57&&a32);
  a04=(-a04);
  a56=(a56?a04:0);
  a56=(a57?a56:0);
  a56=(a51?a56:0);
  a56=(a41?a56:0);
  a54=(a54+a56);
  a56=(a54<a35);
  a00=(a00&&a56);
  a00=(!a00);
  a56=(a00?a54:0);
  a04=arg[0]? arg[0][21] : 0;
  a58=128.;
  a47=(a22!=a35);
  a22=casadi_fabs(a22);
  a53=casadi_inf;
  a22=(a22<a53);
  a48=casadi_fabs(a48);
  a48=(a48<a53);
  a45=casadi_fabs(a45);
  a45=(a45<a53);
  a15=casadi_fabs(a15);
  a15=(a15<a53);
  a20=casadi_fabs(a20);
  a20=(a20<a53);
  a30=casadi_fabs(a30);
  a30=(a30<a53);
  a19=casadi_fabs(a19);
  a19=(a19<a53);
  a06=casadi_fabs(a06);
  a06=(a06<a53);
  a07=casadi_fabs(a07);
  a07=(a07<a53);
  a11=casadi_fabs(a11);
  a11=(a11<a53);
  a27=casadi_fabs(a27);
  a27=(a27<a53);
  a42=casadi_fabs(a42);
  a42=(a42<a53);
  a37=casadi_fabs(a37);
  a37=(a37<a53);
  a12=casadi_fabs(a12);
  a12=(a12<a53);
  a16=casadi_fabs(a16);
  a16=(a16<a53);
  a16=(a16?a01:0);
  a12=(a12?a16:0);
  a37=(a37?a12:0);
  a42=(a42?a37:0);
  a27=(a27?a42:0);
  a11=(a11?a27:0);
  a07=(a07?a11:0);
  a06=(a06?a07:0);
  a19=(a19?a06:0);
  a30=(a30?a19:0);
  a30=(a45?a30:0);
  a30=(a48?a30:0);
  a20=(a20?a30:0);
  a15=(a15?a20:0);
  a45=(a45?a15:0);
  a48=(a48?a45:0);
  a22=(a22?a48:0);
  a47=(a47?a22:0);
  a47=(a01-a47);
  a58=(a58*a47);
  a04=(a04+a58);
  a58=arg[0]? arg[0][22] : 0;
  a04=(a04+a58);
  a58=(a04==a35);
  a47=(!a58);
  a22=casadi_nan;
  a22=(a47?a22:0);
  a56=(a56+a22);
  if (res[0]!=0) res[0][0]=a56;
  a52=(a52?a03:0);
  a59=(a59?a50:0);
  a34=(a57?a34:0);
  a57=(!a57);
  a02=(a02?a23:0);
  a02=(a57?a02:0);
  a34=(a34+a02);
  a34=(a51?a34:0);
  a59=(a59+a34);
  a59=(a41?a59:0);
  a52=(a52+a59);
  a59=(a52+a22);
  if (res[0]!=0) res[0][1]=a59;
  if (res[0]!=0) res[0][2]=a59;
  a31=(a31*a52);
  a10=(a10*a54);
  a10=(a00?a10:0);
  a31=(a31-a10);
  a08=(a08*a52);
  a31=(a31+a08);
  a18=(a18+a31);
  a31=(a18+a22);
  if (res[1]!=0) res[1][0]=a31;
  a26=(a26*a54);
  a26=(a00?a26:0);
  a17=(a17*a52);
  a26=(a26-a17);
  a24=(a24*a52);
  a26=(a26-a24);
  a36=(a36+a26);
  a26=(a36+a22);
  if (res[1]!=0) res[1][1]=a26;
  a38=(a38*a54);
  a38=(a00?a38:0);
  a46=(a46*a52);
  a38=(a38+a46);
  a38=(a38+a46);
  a39=(a39+a38);
  a38=(a39+a22);
  if (res[1]!=0) res[1][2]=a38;
  a44=(a44*a52);
  a55=(a55*a54);
  a55=(a00?a55:0);
  a55=(a44-a55);
  a55=(a55+a44);
  a55=(a55-a43);
  a43=(a55+a22);
  if (res[1]!=0) res[1][3]=a43;
  a43=arg[5]? arg[5][0] : 0;
  a44=arg[5]? arg[5][3] : 0;
  a44=(a44*a54);
  a44=(a00?a44:0);
  a43=(a43+a44);
  a44=(a43+a22);
  if (res[2]!=0) res[2][0]=a44;
  a44=arg[5]? arg[5][1] : 0;
  a38=arg[5]? arg[5][4] : 0;
  a38=(a38*a54);
  a38=(a00?a38:0);
  a44=(a44+a38);
  a38=(a44+a22);
  if (res[2]!=0) res[2][1]=a38;
  a38=arg[5]? arg[5][2] : 0;
  a46=arg[5]? arg[5][5] : 0;
  a46=(a46*a54);
  a00=(a00?a46:0);
  a38=(a38+a00);
  a22=(a38+a22);
  if (res[2]!=0) res[2][2]=a22;
  a40=(a13?a40:0);
  a09=(a29?a09:0);
  a09=(a25?a09:0);
  a40=(a40+a09);
  if (res[3]!=0) res[3][0]=a40;
  a13=(a13?a01:0);
  a29=(a29?a01:0);
  a01=2.;
  a05=(a05?a01:0);
  a57=(a57?a05:0);
  a32=(a32?a57:0);
  a29=(a29+a32);
  a51=(a51?a29:0);
  a41=(a41?a51:0);
  a25=(a25?a41:0);
  a13=(a13+a25);
  a25=(a13==a35);
  a43=(a35<a43);
  a44=(a35<a44);
  a43=(a43&&a44);
  a38=(a35<a38);
  a43=(a43&&a38);
  a38=(a49<=a52);
  a44=(a49<=a18);
  a18=(a28*a18);
  a18=(a14+a18);
  a41=1.0000000000000001e-09;
  a18=(a18+a41);
  a18=(a52<=a18);
  a51=(a49<=a36);
  a28=(a28*a36);
  a14=(a14+a28);
  a14=(a14+a41);
  a52=(a52<=a14);
  a35=(a35<a39);
  a49=(a49<=a55);
  a49=(!a49);
  a55=8.;
  a49=(a49?a55:0);
  a49=(a35?a49:0);
  a35=(!a35);
  a55=7.;
  a35=(a35?a55:0);
  a49=(a49+a35);
  a49=(a52?a49:0);
  a52=(!a52);
  a35=6.;
  a52=(a52?a35:0);
  a49=(a49+a52);
  a49=(a51?a49:0);
  a51=(!a51);
  a52=5.;
  a51=(a51?a52:0);
  a49=(a49+a51);
  a49=(a38?a49:0);
  a51=(!a38);
  a55=4.;
  a51=(a51?a55:0);
  a49=(a49+a51);
  a49=(a18?a49:0);
  a18=(!a18);
  a18=(a18?a35:0);
  a49=(a49+a18);
  a49=(a44?a49:0);
  a44=(!a44);
  a44=(a44?a52:0);
  a49=(a49+a44);
  a38=(a38?a49:0);
  a38=(a38+a51);
  a38=(a43?a38:0);
  a43=(!a43);
  a51=3.;
  a43=(a43?a51:0);
  a38=(a38+a43);
  a38=(a25?a38:0);
  a25=(!a25);
  a25=(a25?a13:0);
  a38=(a38+a25);
  a58=(a58?a38:0);
  a47=(a47?a21:0);
  a58=(a58+a47);
  if (res[4]!=0) res[4][0]=a58;
  if (res[5]!=0) res[5][0]=a04;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f116(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_equal_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_equal_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s62;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_equal_C_rocker_forward:(c[23x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f117(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=23;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f117(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_equal_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_equal_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_equal_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_equal_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_equal_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_equal_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_equal_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_equal_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_equal_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s63;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_equal_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 61;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_equal_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 61*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_equal_C_rocker_forward:(c[23x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f118(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f116(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=23;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f118(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_equal_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_equal_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_equal_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_equal_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_equal_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_equal_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_equal_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_equal_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_equal_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s64;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_equal_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 61;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_equal_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 61*sizeof(casadi_real);
  return 0;
}

/* min_preload_equal_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[23]) */
static int casadi_f119(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a01);
  a06=(a03*a06);
  a06=(a05-a06);
  a04=atan2(a04,a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][5] : 0;
  a09=sin(a08);
  a09=(a09*a07);
  a09=(-a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=cos(a08);
  a11=(a07*a11);
  a11=(a10-a11);
  a09=atan2(a09,a11);
  a11=(a09-a08);
  a11=sin(a11);
  a11=(a07*a11);
  a06=casadi_sq(a06);
  a02=casadi_sq(a02);
  a12=casadi_sq(a03);
  a02=(a02*a12);
  a06=(a06+a02);
  a06=sqrt(a06);
  a11=(a11/a06);
  a06=asin(a11);
  a04=(a04-a06);
  a06=-3.1415926535897931e+00;
  a04=(a04+a06);
  a02=(a04+a01);
  a12=cos(a02);
  a13=(a12*a03);
  if (res[0]!=0) res[0][1]=a13;
  a14=cos(a04);
  a14=(a05*a14);
  if (res[0]!=0) res[0][2]=a14;
  a15=(a08-a09);
  a16=sin(a15);
  a16=(a07*a16);
  a16=(a00+a16);
  if (res[0]!=0) res[0][3]=a16;
  a04=(-a04);
  a04=sin(a04);
  a04=(a05*a04);
  if (res[0]!=0) res[0][4]=a04;
  a02=(-a02);
  a02=sin(a02);
  a04=(a02*a03);
  if (res[0]!=0) res[0][5]=a04;
  a15=cos(a15);
  a04=(a15*a07);
  if (res[0]!=0) res[0][6]=a04;
  a02=(a02*a03);
  if (res[0]!=0) res[0][7]=a02;
  a02=cos(a09);
  a16=(a02*a10);
  if (res[0]!=0) res[0][8]=a16;
  if (res[0]!=0) res[0][9]=a15;
  a09=(-a09);
  a09=sin(a09);
  a09=(a10*a09);
  a09=(a00+a09);
  if (res[0]!=0) res[0][10]=a09;
  a09=1.;
  a17=arg[5]? arg[5][0] : 0;
  a18=0.;
  a19=(a17==a18);
  a19=(a09&&a19);
  if (res[0]!=0) res[0][11]=a19;
  a19=arg[1]? arg[1][0] : 0;
  a20=arg[1]? arg[1][2] : 0;
  a20=(a19*a20);
  a21=arg[1]? arg[1][1] : 0;
  a14=(a14-a13);
  a14=(a21*a14);
  a20=(a20+a14);
  a12=(a12*a19);
  a12=(a12*a03);
  a20=(a20-a12);
  if (res[0]!=0) res[0][12]=a20;
  a12=(a16-a04);
  if (res[0]!=0) res[0][13]=a12;
  a16=(a16*a00);
  if (res[0]!=0) res[0][14]=a16;
  a04=(a04*a00);
  if (res[0]!=0) res[0][15]=a04;
  a04=(a15*a21);
  a04=(a04*a07);
  a02=(a02*a21);
  a02=(a02*a10);
  a04=(a04+a02);
  if (res[0]!=0) res[0][16]=a04;
  a04=3.;
  a04=(a04*a21);
  a19=(a19+a04);
  if (res[0]!=0) res[0][17]=a19;
  a15=(a15*a20);
  if (res[0]!=0) res[0][18]=a15;
  a15=(a17==a18);
  if (res[0]!=0) res[0][19]=a15;
  a17=(a17==a18);
  if (res[0]!=0) res[0][20]=a17;
  a11=casadi_fabs(a11);
  a11=(a11<=a09);
  a11=(!a11);
  a17=2.;
  a11=(a11?a17:0);
  if (res[0]!=0) res[0][21]=a11;
  a11=256.;
  a17=arg[2]? arg[2][0] : 0;
  a17=(a17==a18);
  a18=(a17?a09:0);
  a17=(!a17);
  a06=(a01+a06);
  a15=sin(a08);
  a15=(a15*a07);
  a15=(-a15);
  a20=cos(a08);
  a20=(a07*a20);
  a10=(a10-a20);
  a15=atan2(a15,a10);
  a08=(a15-a08);
  a08=sin(a08);
  a07=(a07*a08);
  a08=cos(a01);
  a08=(a03*a08);
  a05=(a05-a08);
  a08=casadi_sq(a05);
  a01=sin(a01);
  a10=casadi_sq(a01);
  a20=casadi_sq(a03);
  a10=(a10*a20);
  a08=(a08+a10);
  a08=sqrt(a08);
  a07=(a07/a08);
  a07=asin(a07);
  a01=(a01*a03);
  a01=atan2(a01,a05);
  a07=(a07-a01);
  a06=(a06-a07);
  a06=(a06-a15);
  a06=casadi_fabs(a06);
  a15=casadi_inf;
  a06=(a06<a15);
  a06=(a06?a09:0);
  a17=(a17?a06:0);
  a18=(a18+a17);
  a09=(a09-a18);
  a11=(a11*a09);
  if (res[0]!=0) res[0][22]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f119(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_equal_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_equal_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_C_rocker_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_equal_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_equal_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_equal_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_equal_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s62;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_equal_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_rear_only_C_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f120(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52;
  a00=arg[0]? arg[0][18] : 0;
  a01=1.;
  a02=arg[0]? arg[0][10] : 0;
  a03=1.0000000000000000e-14;
  a04=arg[1]? arg[1][4] : 0;
  a05=arg[7]? arg[7][0] : 0;
  a06=(a04<=a05);
  a07=(!a06);
  a06=(a06?a01:0);
  a05=(a04-a05);
  a08=casadi_sq(a05);
  a09=arg[0]? arg[0][0] : 0;
  a08=(a08/a09);
  a08=(a01-a08);
  a08=sqrt(a08);
  a08=(a07?a08:0);
  a06=(a06+a08);
  a08=(a06*a04);
  a09=(a05/a04);
  a10=casadi_sq(a09);
  a11=(a08*a10);
  a12=arg[0]? arg[0][1] : 0;
  a13=(a10*a12);
  a11=(a11+a13);
  a11=(a07?a11:0);
  a11=(a07?a11:0);
  a13=casadi_sq(a06);
  a14=(a13*a12);
  a11=(a11+a14);
  a14=(a06*a13);
  a14=(a04*a14);
  a11=(a11+a14);
  a14=arg[0]? arg[0][2] : 0;
  a15=(a10*a14);
  a15=(-a15);
  a15=(a07?a15:0);
  a15=(a07?a15:0);
  a11=(a11+a15);
  a15=(a13*a14);
  a11=(a11-a15);
  a15=arg[0]? arg[0][3] : 0;
  a15=(a11*a15);
  a16=arg[0]? arg[0][6] : 0;
  a17=(a05*a13);
  a18=arg[0]? arg[0][4] : 0;
  a19=(a18*a10);
  a19=(a07?a19:0);
  a17=(a17+a19);
  a17=(a07?a17:0);
  a19=(a18*a13);
  a17=(a17+a19);
  a19=(a09*a10);
  a04=(a04*a19);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a04=(a07?a04:0);
  a17=(a17+a04);
  a04=arg[0]? arg[0][5] : 0;
  a19=(a04*a10);
  a19=(-a19);
  a19=(a07?a19:0);
  a19=(a07?a19:0);
  a17=(a17+a19);
  a19=(a04*a13);
  a17=(a17-a19);
  a19=(a16*a17);
  a20=(a15+a19);
  a05=(a07?a05:0);
  a05=(a05+a18);
  a21=arg[0]? arg[0][7] : 0;
  a05=(a05-a21);
  a21=(a09*a05);
  a21=(-a21);
  a21=(a07?a21:0);
  a08=(a08+a12);
  a08=(a08-a14);
  a22=(a06*a08);
  a21=(a21-a22);
  a22=(a01+a21);
  a23=(a06*a16);
  a24=arg[0]? arg[0][8] : 0;
  a08=(a09*a08);
  a08=(a07?a08:0);
  a05=(a06*a05);
  a08=(a08-a05);
  a08=(a09*a08);
  a05=(a24*a08);
  a05=(a07?a05:0);
  a05=(a23+a05);
  a22=(a22*a05);
  a05=(a06*a24);
  a25=arg[0]? arg[0][9] : 0;
  a26=(a09*a25);
  a27=arg[1]? arg[1][1] : 0;
  a26=(a26*a27);
  a26=(a07?a26:0);
  a26=(a21+a26);
  a26=(a05*a26);
  a22=(a22-a26);
  a21=(a24*a21);
  a21=(a16+a21);
  a08=(a08*a21);
  a08=(-a08);
  a08=(a07?a08:0);
  a22=(a22+a08);
  a08=(a06*a25);
  a08=(a08*a27);
  a21=-1.;
  a26=(a09*a24);
  a28=(a07?a26:0);
  a28=(a21+a28);
  a08=(a08*a28);
  a22=(a22+a08);
  a08=(a20/a22);
  a28=arg[8]? arg[8][0] : 0;
  a29=(a08*a28);
  a29=(a29+a21);
  a30=casadi_fabs(a29);
  a03=(a03<a30);
  a02=(a02&&a03);
  a30=0.;
  a31=arg[0]? arg[0][11] : 0;
  a32=(a09*a31);
  a33=arg[0]? arg[0][12] : 0;
  a32=(a32*a33);
  a32=(-a32);
  a32=(a07?a32:0);
  a34=(a32/a22);
  a35=arg[9]? arg[9][0] : 0;
  a36=(a34*a35);
  a06=(a06*a33);
  a37=(a06*a31);
  a38=(a37/a22);
  a36=(a36+a38);
  a39=(a09*a16);
  a40=(a04*a39);
  a41=(a18*a26);
  a40=(a40+a41);
  a41=arg[0]? arg[0][13] : 0;
  a42=(a10*a41);
  a42=(a07?a42:0);
  a40=(a40+a42);
  a40=(a07?a40:0);
  a41=(a41*a13);
  a40=(a40+a41);
  a41=(a05*a12);
  a40=(a40+a41);
  a41=(a23*a14);
  a40=(a40+a41);
  a41=(a04*a26);
  a41=(-a41);
  a41=(a07?a41:0);
  a40=(a40+a41);
  a41=(a18*a39);
  a41=(-a41);
  a41=(a07?a41:0);
  a40=(a40+a41);
  a41=arg[0]? arg[0][14] : 0;
  a42=(a10*a41);
  a42=(-a42);
  a42=(a07?a42:0);
  a42=(a07?a42:0);
  a40=(a40+a42);
  a42=(a05*a14);
  a40=(a40-a42);
  a41=(a41*a13);
  a40=(a40-a41);
  a41=(a23*a12);
  a40=(a40-a41);
  a41=(a40/a22);
  a42=(a41*a35);
  a43=(a04*a23);
  a44=(a18*a05);
  a43=(a43+a44);
  a44=(a26*a14);
  a44=(a07?a44:0);
  a43=(a43+a44);
  a44=(a39*a12);
  a44=(a07?a44:0);
  a43=(a43+a44);
  a04=(a04*a05);
  a43=(a43-a04);
  a18=(a18*a23);
  a43=(a43-a18);
  a26=(a26*a12);
  a26=(-a26);
  a26=(a07?a26:0);
  a43=(a43+a26);
  a39=(a39*a14);
  a39=(-a39);
  a39=(a07?a39:0);
  a43=(a43+a39);
  a39=(a43/a22);
  a42=(a42-a39);
  a14=arg[4]? arg[4][0] : 0;
  a26=arg[0]? arg[0][15] : 0;
  a26=(a11*a26);
  a12=arg[0]? arg[0][16] : 0;
  a12=(a11*a12);
  a16=(a16*a12);
  a16=(a26-a16);
  a18=arg[0]? arg[0][17] : 0;
  a10=(a07?a10:0);
  a10=(a07?a10:0);
  a10=(a10+a13);
  a18=(a18*a10);
  a18=(a18*a27);
  a16=(a16-a18);
  a18=(a16/a22);
  a13=(a18*a28);
  a13=(a14+a13);
  a13=(a13/a29);
  a23=(a42*a13);
  a23=(-a23);
  a23=(a03?a23:0);
  a36=(a36+a23);
  a23=(a30<=a36);
  a23=(a23&&a01);
  a02=(a02&&a23);
  a23=(!a02);
  a04=(a01&&a23);
  a05=9.9999999999999998e-13;
  a44=(a06/a22);
  a33=(a33*a09);
  a33=(-a33);
  a07=(a07?a33:0);
  a33=(a07/a22);
  a35=(a33*a35);
  a35=(a44+a35);
  a09=casadi_fabs(a35);
  a09=casadi_fmax(a01,a09);
  a45=casadi_fabs(a42);
  a09=casadi_fmax(a09,a45);
  a05=(a05*a09);
  a25=(a10*a25);
  a27=(a27*a25);
  a27=(a11+a27);
  a25=(a27/a22);
  a09=(a25*a28);
  a09=(a09/a29);
  a42=(a42*a09);
  a42=(a03?a42:0);
  a35=(a35+a42);
  a42=casadi_fabs(a35);
  a05=(a05<a42);
  a05=(a03&&a05);
  a04=(a04&&a05);
  a04=(a04&&a01);
  a42=(a30<a35);
  a42=(!a42);
  a42=(a04&&a42);
  a29=(!a42);
  a04=(a04&&a29);
  a36=(a36/a35);
  a45=(-a36);
  a45=(a05?a45:0);
  a45=(a04?a45:0);
  a46=(a45<a30);
  a00=(a00&&a46);
  a00=(!a00);
  a45=(a00?a45:0);
  a46=arg[0]? arg[0][20] : 0;
  a47=128.;
  a48=(a22!=a30);
  a49=casadi_fabs(a22);
  a50=casadi_inf;
  a49=(a49<a50);
  a43=casadi_fabs(a43);
  a43=(a43<a50);
  a40=casadi_fabs(a40);
  a40=(a40<a50);
  a51=arg[0]? arg[0][19] : 0;
  a51=(a11*a51);
  a17=(a24*a17);
  a52=(a51+a17);
  a52=casadi_fabs(a52);
  a52=(a52<a50);
  a51=(a51+a19);
  a51=casadi_fabs(a51);
  a51=(a51<a50);
  a15=(a15+a17);
  a17=casadi_fabs(a15);
  a17=(a17<a50);
  a20=casadi_fabs(a20);
  a20=(a20<a50);
  a06=casadi_fabs(a06);
  a06=(a06<a50);
  a07=casadi_fabs(a07);
  a07=(a07<a50);
  a10=(a24*a10);
  a11=(a11+a10);
  a19=casadi_fabs(a11);
  a19=(a19<a50);
  a27=casadi_fabs(a27);
  a27=(a27<a50);
  a37=casadi_fabs(a37);
  a37=(a37<a50);
  a32=casadi_fabs(a32);
  a32=(a32<a50);
  a12=(a12*a24);
  a12=(a12-a26);
  a10=(a10*a31);
  a12=(a12+a10);
  a10=casadi_fabs(a12);
  a10=(a10<a50);
  a16=casadi_fabs(a16);
  a16=(a16<a50);
  a16=(a16?a01:0);
  a10=(a10?a16:0);
  a32=(a32?a10:0);
  a37=(a37?a32:0);
  a27=(a27?a37:0);
  a19=(a19?a27:0);
  a07=(a07?a19:0);
  a06=(a06?a07:0);
  a20=(a20?a06:0);
  a17=(a17?a20:0);
  a17=(a40?a17:0);
  a17=(a43?a17:0);
  a51=(a51?a17:0);
  a52=(a52?a51:0);
  a40=(a40?a52:0);
  a43=(a43?a40:0);
  a49=(a49?a43:0);
  a48=(a48?a49:0);
  a48=(a01-a48);
  a47=(a47*a48);
  a46=(a46+a47);
  a47=arg[0]? arg[0][21] : 0;
  a46=(a46+a47);
  a47=(a46==a30);
  a48=(!a47);
  a49=casadi_nan;
  a49=(a48?a49:0);
  a45=(a45+a49);
  if (res[0]!=0) res[0][0]=a45;
  a13=(-a13);
  a13=(a03?a13:0);
  a09=(a09*a36);
  a09=(-a09);
  a03=(a03?a09:0);
  a03=(a05?a03:0);
  a03=(a13+a03);
  a03=(a04?a03:0);
  a09=(!a04);
  a02=(a02?a13:0);
  a02=(a09?a02:0);
  a03=(a03+a02);
  a02=(a03+a49);
  if (res[0]!=0) res[0][1]=a02;
  if (res[0]!=0) res[0][2]=a49;
  a08=(a08*a03);
  a25=(a25*a36);
  a25=(-a25);
  a25=(a05?a25:0);
  a25=(a04?a25:0);
  a25=(a00?a25:0);
  a08=(a08-a25);
  a18=(a18+a08);
  a08=(a18+a49);
  if (res[1]!=0) res[1][0]=a08;
  a12=(a12/a22);
  a11=(a11/a22);
  a11=(a11*a36);
  a11=(-a11);
  a11=(a05?a11:0);
  a11=(a04?a11:0);
  a11=(a00?a11:0);
  a15=(a15/a22);
  a15=(a15*a03);
  a11=(a11-a15);
  a12=(a12+a11);
  a11=(a12+a49);
  if (res[1]!=0) res[1][1]=a11;
  a33=(a33*a36);
  a33=(-a33);
  a33=(a05?a33:0);
  a33=(a04?a33:0);
  a33=(a00?a33:0);
  a41=(a41*a03);
  a33=(a33+a41);
  a34=(a34+a33);
  a33=(a34+a49);
  if (res[1]!=0) res[1][2]=a33;
  a39=(a39*a03);
  a44=(a44*a36);
  a44=(-a44);
  a44=(a05?a44:0);
  a44=(a04?a44:0);
  a44=(a00?a44:0);
  a39=(a39-a44);
  a39=(a39-a38);
  a38=(a39+a49);
  if (res[1]!=0) res[1][3]=a38;
  a38=arg[5]? arg[5][0] : 0;
  a44=arg[5]? arg[5][3] : 0;
  a44=(a44*a36);
  a44=(-a44);
  a44=(a05?a44:0);
  a44=(a04?a44:0);
  a44=(a00?a44:0);
  a38=(a38+a44);
  a44=(a38+a49);
  if (res[2]!=0) res[2][0]=a44;
  a44=arg[5]? arg[5][1] : 0;
  a33=arg[5]? arg[5][4] : 0;
  a33=(a33*a36);
  a33=(-a33);
  a33=(a05?a33:0);
  a33=(a04?a33:0);
  a33=(a00?a33:0);
  a44=(a44+a33);
  a33=(a44+a49);
  if (res[2]!=0) res[2][1]=a33;
  a33=arg[5]? arg[5][2] : 0;
  a41=arg[5]? arg[5][5] : 0;
  a41=(a41*a36);
  a41=(-a41);
  a05=(a05?a41:0);
  a04=(a04?a05:0);
  a00=(a00?a04:0);
  a33=(a33+a00);
  a49=(a33+a49);
  if (res[2]!=0) res[2][2]=a49;
  a35=(a42?a35:0);
  if (res[3]!=0) res[3][0]=a35;
  a42=(a42?a01:0);
  a01=2.;
  a23=(a23?a01:0);
  a09=(a09?a23:0);
  a29=(a29?a09:0);
  a42=(a42+a29);
  a29=(a42==a30);
  a38=(a30<a38);
  a44=(a30<a44);
  a38=(a38&&a44);
  a33=(a30<a33);
  a38=(a38&&a33);
  a33=-1.0000000000000001e-09;
  a44=(a33<=a03);
  a09=(a33<=a18);
  a18=(a28*a18);
  a18=(a14+a18);
  a23=1.0000000000000001e-09;
  a18=(a18+a23);
  a03=(a03<=a18);
  a18=(a33<=a12);
  a28=(a28*a12);
  a14=(a14+a28);
  a14=(a14+a23);
  a14=(a30<=a14);
  a30=(a30<a34);
  a33=(a33<=a39);
  a33=(!a33);
  a39=8.;
  a33=(a33?a39:0);
  a33=(a30?a33:0);
  a30=(!a30);
  a39=7.;
  a30=(a30?a39:0);
  a33=(a33+a30);
  a33=(a14?a33:0);
  a14=(!a14);
  a30=6.;
  a14=(a14?a30:0);
  a33=(a33+a14);
  a33=(a18?a33:0);
  a18=(!a18);
  a14=5.;
  a18=(a18?a14:0);
  a33=(a33+a18);
  a33=(a03?a33:0);
  a03=(!a03);
  a03=(a03?a30:0);
  a33=(a33+a03);
  a33=(a09?a33:0);
  a09=(!a09);
  a09=(a09?a14:0);
  a33=(a33+a09);
  a33=(a44?a33:0);
  a44=(!a44);
  a09=4.;
  a44=(a44?a09:0);
  a33=(a33+a44);
  a33=(a38?a33:0);
  a38=(!a38);
  a44=3.;
  a38=(a38?a44:0);
  a33=(a33+a38);
  a33=(a29?a33:0);
  a29=(!a29);
  a29=(a29?a42:0);
  a33=(a33+a29);
  a47=(a47?a33:0);
  a48=(a48?a21:0);
  a47=(a47+a48);
  if (res[4]!=0) res[4][0]=a47;
  if (res[5]!=0) res[5][0]=a46;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f120(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_rear_only_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_rear_only_C_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f121(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f121(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_rear_only_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_rear_only_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_rear_only_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_rear_only_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_rear_only_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_rear_only_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_rear_only_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_rear_only_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_rear_only_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_rear_only_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 53;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_rear_only_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 53*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_rear_only_C_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f122(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f120(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f122(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_rear_only_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_rear_only_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_rear_only_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_rear_only_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_rear_only_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_rear_only_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_rear_only_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_rear_only_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_rear_only_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_rear_only_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 53;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_rear_only_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 53*sizeof(casadi_real);
  return 0;
}

/* min_preload_rear_only_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[22]) */
static int casadi_f123(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a01);
  a06=(a03*a06);
  a06=(a05-a06);
  a04=atan2(a04,a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][5] : 0;
  a09=sin(a08);
  a09=(a09*a07);
  a09=(-a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=cos(a08);
  a11=(a07*a11);
  a11=(a10-a11);
  a09=atan2(a09,a11);
  a11=(a09-a08);
  a11=sin(a11);
  a11=(a07*a11);
  a06=casadi_sq(a06);
  a02=casadi_sq(a02);
  a12=casadi_sq(a03);
  a02=(a02*a12);
  a06=(a06+a02);
  a06=sqrt(a06);
  a11=(a11/a06);
  a06=asin(a11);
  a04=(a04-a06);
  a06=-3.1415926535897931e+00;
  a04=(a04+a06);
  a02=(a04+a01);
  a12=cos(a02);
  a13=(a12*a03);
  if (res[0]!=0) res[0][1]=a13;
  a14=cos(a04);
  a14=(a05*a14);
  if (res[0]!=0) res[0][2]=a14;
  a15=(-a09);
  a15=sin(a15);
  a15=(a10*a15);
  a15=(a00+a15);
  if (res[0]!=0) res[0][3]=a15;
  a04=(-a04);
  a04=sin(a04);
  a04=(a05*a04);
  if (res[0]!=0) res[0][4]=a04;
  a02=(-a02);
  a02=sin(a02);
  a04=(a02*a03);
  if (res[0]!=0) res[0][5]=a04;
  a04=(a08-a09);
  a15=cos(a04);
  a16=(a15*a07);
  if (res[0]!=0) res[0][6]=a16;
  a02=(a02*a03);
  if (res[0]!=0) res[0][7]=a02;
  a09=cos(a09);
  a02=(a09*a10);
  if (res[0]!=0) res[0][8]=a02;
  if (res[0]!=0) res[0][9]=a15;
  a17=1.;
  a18=arg[5]? arg[5][0] : 0;
  a19=0.;
  a20=(a18==a19);
  a20=(a17&&a20);
  if (res[0]!=0) res[0][10]=a20;
  a20=arg[1]? arg[1][0] : 0;
  a21=arg[1]? arg[1][2] : 0;
  a21=(a20*a21);
  a22=arg[1]? arg[1][1] : 0;
  a14=(a14-a13);
  a14=(a22*a14);
  a21=(a21+a14);
  a12=(a12*a20);
  a12=(a12*a03);
  a21=(a21-a12);
  if (res[0]!=0) res[0][11]=a21;
  a12=(a02-a16);
  if (res[0]!=0) res[0][12]=a12;
  a02=(a02*a00);
  if (res[0]!=0) res[0][13]=a02;
  a16=(a16*a00);
  if (res[0]!=0) res[0][14]=a16;
  a16=(a15*a22);
  a16=(a16*a07);
  a09=(a09*a22);
  a09=(a09*a10);
  a16=(a16+a09);
  if (res[0]!=0) res[0][15]=a16;
  a16=3.;
  a16=(a16*a22);
  a20=(a20+a16);
  if (res[0]!=0) res[0][16]=a20;
  a15=(a15*a21);
  if (res[0]!=0) res[0][17]=a15;
  a18=(a18==a19);
  if (res[0]!=0) res[0][18]=a18;
  a04=sin(a04);
  a04=(a07*a04);
  a00=(a00+a04);
  if (res[0]!=0) res[0][19]=a00;
  a11=casadi_fabs(a11);
  a11=(a11<=a17);
  a11=(!a11);
  a00=2.;
  a11=(a11?a00:0);
  if (res[0]!=0) res[0][20]=a11;
  a11=256.;
  a00=arg[2]? arg[2][0] : 0;
  a00=(a00==a19);
  a19=(a00?a17:0);
  a00=(!a00);
  a06=(a01+a06);
  a04=sin(a08);
  a04=(a04*a07);
  a04=(-a04);
  a18=cos(a08);
  a18=(a07*a18);
  a10=(a10-a18);
  a04=atan2(a04,a10);
  a08=(a04-a08);
  a08=sin(a08);
  a07=(a07*a08);
  a08=cos(a01);
  a08=(a03*a08);
  a05=(a05-a08);
  a08=casadi_sq(a05);
  a01=sin(a01);
  a10=casadi_sq(a01);
  a18=casadi_sq(a03);
  a10=(a10*a18);
  a08=(a08+a10);
  a08=sqrt(a08);
  a07=(a07/a08);
  a07=asin(a07);
  a01=(a01*a03);
  a01=atan2(a01,a05);
  a07=(a07-a01);
  a06=(a06-a07);
  a06=(a06-a04);
  a06=casadi_fabs(a06);
  a04=casadi_inf;
  a06=(a06<a04);
  a06=(a06?a17:0);
  a00=(a00?a06:0);
  a19=(a19+a00);
  a17=(a17-a19);
  a11=(a11*a17);
  if (res[0]!=0) res[0][21]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f123(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_rear_only_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_C_rocker_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_rear_only_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_rear_only_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_rear_only_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_rear_only_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_rear_only_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_middle_only_C_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,flat[6],signed,H,friction,face_friction)->(x[3],q[4],flat_loads[3],slope,code,status) */
static int casadi_f124(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53;
  a00=arg[0]? arg[0][17] : 0;
  a01=1.;
  a02=arg[0]? arg[0][10] : 0;
  a03=1.0000000000000000e-14;
  a04=-1.;
  a05=arg[1]? arg[1][4] : 0;
  a06=arg[7]? arg[7][0] : 0;
  a07=(a05<=a06);
  a08=(!a07);
  a07=(a07?a01:0);
  a06=(a05-a06);
  a09=casadi_sq(a06);
  a10=arg[0]? arg[0][0] : 0;
  a09=(a09/a10);
  a09=(a01-a09);
  a09=sqrt(a09);
  a09=(a08?a09:0);
  a07=(a07+a09);
  a09=(a07*a05);
  a10=(a06/a05);
  a11=casadi_sq(a10);
  a12=(a09*a11);
  a13=arg[0]? arg[0][1] : 0;
  a14=(a11*a13);
  a12=(a12+a14);
  a12=(a08?a12:0);
  a12=(a08?a12:0);
  a14=casadi_sq(a07);
  a15=(a14*a13);
  a12=(a12+a15);
  a15=(a07*a14);
  a15=(a05*a15);
  a12=(a12+a15);
  a15=arg[0]? arg[0][2] : 0;
  a16=(a11*a15);
  a16=(-a16);
  a16=(a08?a16:0);
  a16=(a08?a16:0);
  a12=(a12+a16);
  a16=(a14*a15);
  a12=(a12-a16);
  a16=arg[0]? arg[0][3] : 0;
  a16=(a12*a16);
  a17=arg[0]? arg[0][6] : 0;
  a18=(a06*a14);
  a19=arg[0]? arg[0][4] : 0;
  a20=(a19*a11);
  a20=(a08?a20:0);
  a18=(a18+a20);
  a18=(a08?a18:0);
  a20=(a19*a14);
  a18=(a18+a20);
  a20=(a10*a11);
  a05=(a05*a20);
  a05=(a08?a05:0);
  a05=(a08?a05:0);
  a05=(a08?a05:0);
  a18=(a18+a05);
  a05=arg[0]? arg[0][5] : 0;
  a20=(a05*a11);
  a20=(-a20);
  a20=(a08?a20:0);
  a20=(a08?a20:0);
  a18=(a18+a20);
  a20=(a05*a14);
  a18=(a18-a20);
  a20=(a17*a18);
  a21=(a16+a20);
  a06=(a08?a06:0);
  a06=(a06+a19);
  a22=arg[0]? arg[0][7] : 0;
  a06=(a06-a22);
  a22=(a10*a06);
  a22=(-a22);
  a22=(a08?a22:0);
  a09=(a09+a13);
  a09=(a09-a15);
  a23=(a07*a09);
  a22=(a22-a23);
  a23=(a01+a22);
  a24=arg[0]? arg[0][8] : 0;
  a25=(a07*a24);
  a09=(a10*a09);
  a09=(a08?a09:0);
  a06=(a07*a06);
  a09=(a09-a06);
  a09=(a10*a09);
  a06=(a17*a09);
  a06=(a08?a06:0);
  a06=(a25+a06);
  a23=(a23*a06);
  a06=(a07*a17);
  a26=arg[0]? arg[0][9] : 0;
  a27=(a10*a26);
  a28=arg[1]? arg[1][1] : 0;
  a27=(a27*a28);
  a27=(a08?a27:0);
  a27=(a22+a27);
  a27=(a06*a27);
  a23=(a23-a27);
  a22=(a17*a22);
  a22=(a24+a22);
  a09=(a09*a22);
  a09=(-a09);
  a09=(a08?a09:0);
  a23=(a23+a09);
  a09=(a07*a26);
  a09=(a09*a28);
  a22=(a10*a17);
  a27=(a08?a22:0);
  a27=(a04+a27);
  a09=(a09*a27);
  a23=(a23+a09);
  a09=(a21/a23);
  a27=arg[8]? arg[8][0] : 0;
  a29=(a09*a27);
  a29=(a04-a29);
  a30=casadi_fabs(a29);
  a03=(a03<a30);
  a02=(a02&&a03);
  a30=0.;
  a31=arg[0]? arg[0][11] : 0;
  a32=(a10*a31);
  a33=arg[0]? arg[0][12] : 0;
  a32=(a32*a33);
  a32=(-a32);
  a32=(a08?a32:0);
  a34=(a32/a23);
  a35=arg[9]? arg[9][0] : 0;
  a36=(a34*a35);
  a07=(a07*a33);
  a37=(a07*a31);
  a38=(a37/a23);
  a36=(a36+a38);
  a39=(a10*a24);
  a40=(a05*a39);
  a41=(a19*a22);
  a40=(a40+a41);
  a41=arg[0]? arg[0][13] : 0;
  a42=(a11*a41);
  a42=(a08?a42:0);
  a40=(a40+a42);
  a40=(a08?a40:0);
  a41=(a41*a14);
  a40=(a40+a41);
  a41=(a06*a13);
  a40=(a40+a41);
  a41=(a25*a15);
  a40=(a40+a41);
  a41=(a05*a22);
  a41=(-a41);
  a41=(a08?a41:0);
  a40=(a40+a41);
  a41=(a19*a39);
  a41=(-a41);
  a41=(a08?a41:0);
  a40=(a40+a41);
  a41=arg[0]? arg[0][14] : 0;
  a42=(a11*a41);
  a42=(-a42);
  a42=(a08?a42:0);
  a42=(a08?a42:0);
  a40=(a40+a42);
  a42=(a06*a15);
  a40=(a40-a42);
  a41=(a41*a14);
  a40=(a40-a41);
  a41=(a25*a13);
  a40=(a40-a41);
  a41=(a40/a23);
  a42=(a41*a35);
  a43=(a05*a25);
  a44=(a19*a06);
  a43=(a43+a44);
  a44=(a22*a15);
  a44=(a08?a44:0);
  a43=(a43+a44);
  a44=(a39*a13);
  a44=(a08?a44:0);
  a43=(a43+a44);
  a05=(a05*a06);
  a43=(a43-a05);
  a19=(a19*a25);
  a43=(a43-a19);
  a22=(a22*a13);
  a22=(-a22);
  a22=(a08?a22:0);
  a43=(a43+a22);
  a39=(a39*a15);
  a39=(-a39);
  a39=(a08?a39:0);
  a43=(a43+a39);
  a39=(a43/a23);
  a42=(a42-a39);
  a15=arg[4]? arg[4][0] : 0;
  a22=arg[0]? arg[0][15] : 0;
  a22=(a12*a22);
  a13=(a22*a17);
  a19=arg[0]? arg[0][16] : 0;
  a19=(a12*a19);
  a13=(a13-a19);
  a11=(a08?a11:0);
  a11=(a08?a11:0);
  a11=(a11+a14);
  a17=(a17*a11);
  a31=(a17*a31);
  a13=(a13+a31);
  a31=(a13/a23);
  a14=(a31*a27);
  a14=(a15+a14);
  a14=(a14/a29);
  a25=(a42*a14);
  a25=(-a25);
  a25=(a03?a25:0);
  a36=(a36+a25);
  a25=(a30<=a36);
  a25=(a25&&a01);
  a02=(a02&&a25);
  a25=(!a02);
  a05=(a01&&a25);
  a06=9.9999999999999998e-13;
  a44=(a07/a23);
  a33=(a33*a10);
  a33=(-a33);
  a08=(a08?a33:0);
  a33=(a08/a23);
  a35=(a33*a35);
  a35=(a44+a35);
  a10=casadi_fabs(a35);
  a10=casadi_fmax(a01,a10);
  a45=casadi_fabs(a42);
  a10=casadi_fmax(a10,a45);
  a06=(a06*a10);
  a17=(a12+a17);
  a10=(a17/a23);
  a45=(a10*a27);
  a45=(a45/a29);
  a42=(a42*a45);
  a42=(-a42);
  a42=(a03?a42:0);
  a35=(a35+a42);
  a42=casadi_fabs(a35);
  a06=(a06<a42);
  a06=(a03&&a06);
  a05=(a05&&a06);
  a05=(a05&&a01);
  a42=(a30<a35);
  a42=(!a42);
  a42=(a05&&a42);
  a29=(!a42);
  a05=(a05&&a29);
  a36=(a36/a35);
  a46=(-a36);
  a46=(a06?a46:0);
  a46=(a05?a46:0);
  a47=(a46<a30);
  a00=(a00&&a47);
  a00=(!a00);
  a46=(a00?a46:0);
  a47=arg[0]? arg[0][20] : 0;
  a48=128.;
  a49=(a23!=a30);
  a50=casadi_fabs(a23);
  a51=casadi_inf;
  a50=(a50<a51);
  a43=casadi_fabs(a43);
  a43=(a43<a51);
  a40=casadi_fabs(a40);
  a40=(a40<a51);
  a21=casadi_fabs(a21);
  a21=(a21<a51);
  a18=(a24*a18);
  a16=(a16+a18);
  a52=casadi_fabs(a16);
  a52=(a52<a51);
  a53=arg[0]? arg[0][18] : 0;
  a53=(a12*a53);
  a20=(a53+a20);
  a20=casadi_fabs(a20);
  a20=(a20<a51);
  a53=(a53+a18);
  a53=casadi_fabs(a53);
  a53=(a53<a51);
  a07=casadi_fabs(a07);
  a07=(a07<a51);
  a08=casadi_fabs(a08);
  a08=(a08<a51);
  a17=casadi_fabs(a17);
  a17=(a17<a51);
  a26=(a11*a26);
  a26=(a28*a26);
  a12=(a12+a26);
  a26=casadi_fabs(a12);
  a26=(a26<a51);
  a37=casadi_fabs(a37);
  a37=(a37<a51);
  a32=casadi_fabs(a32);
  a32=(a32<a51);
  a13=casadi_fabs(a13);
  a13=(a13<a51);
  a24=(a24*a22);
  a19=(a19-a24);
  a24=arg[0]? arg[0][19] : 0;
  a24=(a24*a11);
  a24=(a24*a28);
  a19=(a19-a24);
  a24=casadi_fabs(a19);
  a24=(a24<a51);
  a24=(a24?a01:0);
  a13=(a13?a24:0);
  a32=(a32?a13:0);
  a37=(a37?a32:0);
  a26=(a26?a37:0);
  a17=(a17?a26:0);
  a08=(a08?a17:0);
  a07=(a07?a08:0);
  a53=(a53?a07:0);
  a20=(a20?a53:0);
  a20=(a40?a20:0);
  a20=(a43?a20:0);
  a52=(a52?a20:0);
  a21=(a21?a52:0);
  a40=(a40?a21:0);
  a43=(a43?a40:0);
  a50=(a50?a43:0);
  a49=(a49?a50:0);
  a49=(a01-a49);
  a48=(a48*a49);
  a47=(a47+a48);
  a48=arg[0]? arg[0][21] : 0;
  a47=(a47+a48);
  a48=(a47==a30);
  a49=(!a48);
  a50=casadi_nan;
  a50=(a49?a50:0);
  a46=(a46+a50);
  if (res[0]!=0) res[0][0]=a46;
  if (res[0]!=0) res[0][1]=a50;
  a14=(-a14);
  a14=(a03?a14:0);
  a45=(a45*a36);
  a03=(a03?a45:0);
  a03=(a06?a03:0);
  a03=(a14+a03);
  a03=(a05?a03:0);
  a45=(!a05);
  a02=(a02?a14:0);
  a02=(a45?a02:0);
  a03=(a03+a02);
  a02=(a03+a50);
  if (res[0]!=0) res[0][2]=a02;
  a19=(a19/a23);
  a16=(a16/a23);
  a16=(a16*a03);
  a12=(a12/a23);
  a12=(a12*a36);
  a12=(-a12);
  a12=(a06?a12:0);
  a12=(a05?a12:0);
  a12=(a00?a12:0);
  a16=(a16-a12);
  a19=(a19+a16);
  a16=(a19+a50);
  if (res[1]!=0) res[1][0]=a16;
  a10=(a10*a36);
  a10=(-a10);
  a10=(a06?a10:0);
  a10=(a05?a10:0);
  a10=(a00?a10:0);
  a09=(a09*a03);
  a10=(a10-a09);
  a31=(a31+a10);
  a10=(a31+a50);
  if (res[1]!=0) res[1][1]=a10;
  a33=(a33*a36);
  a33=(-a33);
  a33=(a06?a33:0);
  a33=(a05?a33:0);
  a33=(a00?a33:0);
  a41=(a41*a03);
  a33=(a33+a41);
  a34=(a34+a33);
  a33=(a34+a50);
  if (res[1]!=0) res[1][2]=a33;
  a39=(a39*a03);
  a44=(a44*a36);
  a44=(-a44);
  a44=(a06?a44:0);
  a44=(a05?a44:0);
  a44=(a00?a44:0);
  a39=(a39-a44);
  a39=(a39-a38);
  a38=(a39+a50);
  if (res[1]!=0) res[1][3]=a38;
  a38=arg[5]? arg[5][0] : 0;
  a44=arg[5]? arg[5][3] : 0;
  a44=(a44*a36);
  a44=(-a44);
  a44=(a06?a44:0);
  a44=(a05?a44:0);
  a44=(a00?a44:0);
  a38=(a38+a44);
  a44=(a38+a50);
  if (res[2]!=0) res[2][0]=a44;
  a44=arg[5]? arg[5][1] : 0;
  a33=arg[5]? arg[5][4] : 0;
  a33=(a33*a36);
  a33=(-a33);
  a33=(a06?a33:0);
  a33=(a05?a33:0);
  a33=(a00?a33:0);
  a44=(a44+a33);
  a33=(a44+a50);
  if (res[2]!=0) res[2][1]=a33;
  a33=arg[5]? arg[5][2] : 0;
  a41=arg[5]? arg[5][5] : 0;
  a41=(a41*a36);
  a41=(-a41);
  a06=(a06?a41:0);
  a05=(a05?a06:0);
  a00=(a00?a05:0);
  a33=(a33+a00);
  a50=(a33+a50);
  if (res[2]!=0) res[2][2]=a50;
  a35=(a42?a35:0);
  if (res[3]!=0) res[3][0]=a35;
  a42=(a42?a01:0);
  a01=2.;
  a25=(a25?a01:0);
  a45=(a45?a25:0);
  a29=(a29?a45:0);
  a42=(a42+a29);
  a29=(a42==a30);
  a38=(a30<a38);
  a44=(a30<a44);
  a38=(a38&&a44);
  a33=(a30<a33);
  a38=(a38&&a33);
  a33=-1.0000000000000001e-09;
  a44=(a33<=a19);
  a19=(a27*a19);
  a19=(a15+a19);
  a45=1.0000000000000001e-09;
  a19=(a19+a45);
  a19=(a30<=a19);
  a25=(a33<=a03);
  a01=(a33<=a31);
  a27=(a27*a31);
  a15=(a15+a27);
  a15=(a15+a45);
  a03=(a03<=a15);
  a30=(a30<a34);
  a33=(a33<=a39);
  a33=(!a33);
  a39=8.;
  a33=(a33?a39:0);
  a33=(a30?a33:0);
  a30=(!a30);
  a39=7.;
  a30=(a30?a39:0);
  a33=(a33+a30);
  a33=(a03?a33:0);
  a03=(!a03);
  a30=6.;
  a03=(a03?a30:0);
  a33=(a33+a03);
  a33=(a01?a33:0);
  a01=(!a01);
  a03=5.;
  a01=(a01?a03:0);
  a33=(a33+a01);
  a33=(a25?a33:0);
  a25=(!a25);
  a01=4.;
  a25=(a25?a01:0);
  a33=(a33+a25);
  a33=(a19?a33:0);
  a19=(!a19);
  a19=(a19?a30:0);
  a33=(a33+a19);
  a33=(a44?a33:0);
  a44=(!a44);
  a44=(a44?a03:0);
  a33=(a33+a44);
  a33=(a38?a33:0);
  a38=(!a38);
  a44=3.;
  a38=(a38?a44:0);
  a33=(a33+a38);
  a33=(a29?a33:0);
  a29=(!a29);
  a29=(a29?a42:0);
  a33=(a33+a29);
  a48=(a48?a33:0);
  a49=(a49?a04:0);
  a48=(a48+a49);
  if (res[4]!=0) res[4][0]=a48;
  if (res[5]!=0) res[5][0]=a47;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f124(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_middle_only_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    case 9: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10;
  if (sz_res) *sz_res = 6;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 10*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 6*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_middle_only_C_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],signed[1x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],slope[1x4096],code[1x4096],status[1x4096]) */
static int casadi_f125(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f125(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_middle_only_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_middle_only_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_middle_only_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_middle_only_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_middle_only_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_middle_only_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_middle_only_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_middle_only_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_middle_only_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    case 9: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_middle_only_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    case 4: return casadi_s13;
    case 5: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 54;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_middle_only_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 54*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_middle_only_C_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],signed[1x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],slope[1x128],code[1x128],status[1x128]) */
static int casadi_f126(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+10;
  for (i=0; i<10; ++i) arg1[i]=arg[i];
  res1 = res+6;
  for (i=0; i<6; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f124(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (arg1[9]) arg1[9]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
    if (res1[4]) res1[4]+=1;
    if (res1[5]) res1[5]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f126(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_middle_only_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_middle_only_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_middle_only_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_middle_only_C_rocker_forward_n_in(void) { return 10;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_middle_only_C_rocker_forward_n_out(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_middle_only_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_middle_only_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "signed";
    case 7: return "H";
    case 8: return "friction";
    case 9: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_middle_only_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "slope";
    case 4: return "code";
    case 5: return "status";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_middle_only_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    case 9: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_middle_only_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    case 4: return casadi_s17;
    case 5: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20;
  if (sz_res) *sz_res = 12;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 54;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_middle_only_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 20*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 12*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 54*sizeof(casadi_real);
  return 0;
}

/* min_preload_middle_only_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6],signed)->(c[22]) */
static int casadi_f127(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=arg[0]? arg[0][4] : 0;
  a01=casadi_sq(a00);
  if (res[0]!=0) res[0][0]=a01;
  a01=arg[0]? arg[0][6] : 0;
  a02=sin(a01);
  a03=arg[0]? arg[0][3] : 0;
  a04=(a02*a03);
  a05=arg[0]? arg[0][2] : 0;
  a06=cos(a01);
  a06=(a03*a06);
  a06=(a05-a06);
  a04=atan2(a04,a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][5] : 0;
  a09=sin(a08);
  a09=(a09*a07);
  a09=(-a09);
  a10=arg[0]? arg[0][0] : 0;
  a11=cos(a08);
  a11=(a07*a11);
  a11=(a10-a11);
  a09=atan2(a09,a11);
  a11=(a09-a08);
  a11=sin(a11);
  a11=(a07*a11);
  a06=casadi_sq(a06);
  a02=casadi_sq(a02);
  a12=casadi_sq(a03);
  a02=(a02*a12);
  a06=(a06+a02);
  a06=sqrt(a06);
  a11=(a11/a06);
  a06=asin(a11);
  a04=(a04-a06);
  a06=-3.1415926535897931e+00;
  a04=(a04+a06);
  a02=(a04+a01);
  a12=cos(a02);
  a13=(a12*a03);
  if (res[0]!=0) res[0][1]=a13;
  a14=cos(a04);
  a14=(a05*a14);
  if (res[0]!=0) res[0][2]=a14;
  a15=(a08-a09);
  a16=sin(a15);
  a16=(a07*a16);
  a16=(a00+a16);
  if (res[0]!=0) res[0][3]=a16;
  a04=(-a04);
  a04=sin(a04);
  a04=(a05*a04);
  if (res[0]!=0) res[0][4]=a04;
  a02=(-a02);
  a02=sin(a02);
  a04=(a02*a03);
  if (res[0]!=0) res[0][5]=a04;
  a04=cos(a09);
  a16=(a04*a10);
  if (res[0]!=0) res[0][6]=a16;
  a02=(a02*a03);
  if (res[0]!=0) res[0][7]=a02;
  a15=cos(a15);
  a02=(a15*a07);
  if (res[0]!=0) res[0][8]=a02;
  if (res[0]!=0) res[0][9]=a15;
  a17=1.;
  a18=arg[5]? arg[5][0] : 0;
  a19=0.;
  a20=(a18==a19);
  a20=(a17&&a20);
  if (res[0]!=0) res[0][10]=a20;
  a20=arg[1]? arg[1][0] : 0;
  a21=arg[1]? arg[1][2] : 0;
  a21=(a20*a21);
  a22=arg[1]? arg[1][1] : 0;
  a14=(a14-a13);
  a14=(a22*a14);
  a21=(a21+a14);
  a12=(a12*a20);
  a12=(a12*a03);
  a21=(a21-a12);
  if (res[0]!=0) res[0][11]=a21;
  a12=(a16-a02);
  if (res[0]!=0) res[0][12]=a12;
  a16=(a16*a00);
  if (res[0]!=0) res[0][13]=a16;
  a02=(a02*a00);
  if (res[0]!=0) res[0][14]=a02;
  a02=3.;
  a02=(a02*a22);
  a20=(a20+a02);
  if (res[0]!=0) res[0][15]=a20;
  a20=(a15*a22);
  a20=(a20*a07);
  a04=(a04*a22);
  a04=(a04*a10);
  a20=(a20+a04);
  if (res[0]!=0) res[0][16]=a20;
  a18=(a18==a19);
  if (res[0]!=0) res[0][17]=a18;
  a09=(-a09);
  a09=sin(a09);
  a09=(a10*a09);
  a00=(a00+a09);
  if (res[0]!=0) res[0][18]=a00;
  a15=(a15*a21);
  if (res[0]!=0) res[0][19]=a15;
  a11=casadi_fabs(a11);
  a11=(a11<=a17);
  a11=(!a11);
  a15=2.;
  a11=(a11?a15:0);
  if (res[0]!=0) res[0][20]=a11;
  a11=256.;
  a15=arg[2]? arg[2][0] : 0;
  a15=(a15==a19);
  a19=(a15?a17:0);
  a15=(!a15);
  a06=(a01+a06);
  a21=sin(a08);
  a21=(a21*a07);
  a21=(-a21);
  a00=cos(a08);
  a00=(a07*a00);
  a10=(a10-a00);
  a21=atan2(a21,a10);
  a08=(a21-a08);
  a08=sin(a08);
  a07=(a07*a08);
  a08=cos(a01);
  a08=(a03*a08);
  a05=(a05-a08);
  a08=casadi_sq(a05);
  a01=sin(a01);
  a10=casadi_sq(a01);
  a00=casadi_sq(a03);
  a10=(a10*a00);
  a08=(a08+a10);
  a08=sqrt(a08);
  a07=(a07/a08);
  a07=asin(a07);
  a01=(a01*a03);
  a01=atan2(a01,a05);
  a07=(a07-a01);
  a06=(a06-a07);
  a06=(a06-a21);
  a06=casadi_fabs(a06);
  a21=casadi_inf;
  a06=(a06<a21);
  a06=(a06?a17:0);
  a15=(a15?a06:0);
  a19=(a19+a15);
  a17=(a17-a19);
  a11=(a11*a17);
  if (res[0]!=0) res[0][21]=a11;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f127(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_middle_only_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_C_rocker_forward_consts_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_middle_only_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_middle_only_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    case 5: return "signed";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_middle_only_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_middle_only_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_middle_only_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* min_preload_zero_C_rocker_forward:(c[22],geom[7],loads[3],spring[2],cohesion,flat[6],H,friction,face_friction)->(x[3],q[4],flat_loads[3],ok) */
static int casadi_f128(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142;
  a000=0.;
  if (res[0]!=0) res[0][0]=a000;
  a001=arg[1]? arg[1][4] : 0;
  a002=arg[6]? arg[6][0] : 0;
  a003=(a001<=a002);
  a004=(!a003);
  a005=arg[0]? arg[0][1] : 0;
  a002=(a001-a002);
  a006=(a002/a001);
  a007=arg[0]? arg[0][0] : 0;
  a008=(a006*a007);
  a009=(a005*a008);
  a010=arg[0]? arg[0][3] : 0;
  a011=arg[0]? arg[0][2] : 0;
  a012=(a006*a011);
  a013=(a010*a012);
  a009=(a009+a013);
  a013=casadi_sq(a006);
  a014=arg[0]? arg[0][4] : 0;
  a015=(a013*a014);
  a015=(a004?a015:0);
  a009=(a009+a015);
  a009=(a004?a009:0);
  a015=1.;
  a003=(a003?a015:0);
  a016=casadi_sq(a002);
  a017=arg[0]? arg[0][5] : 0;
  a016=(a016/a017);
  a016=(a015-a016);
  a016=sqrt(a016);
  a016=(a004?a016:0);
  a003=(a003+a016);
  a016=casadi_sq(a003);
  a014=(a014*a016);
  a009=(a009+a014);
  a014=(a003*a011);
  a017=arg[0]? arg[0][6] : 0;
  a018=(a014*a017);
  a009=(a009+a018);
  a018=(a003*a007);
  a019=arg[0]? arg[0][7] : 0;
  a020=(a018*a019);
  a009=(a009+a020);
  a020=(a005*a012);
  a020=(-a020);
  a020=(a004?a020:0);
  a009=(a009+a020);
  a020=(a010*a008);
  a020=(-a020);
  a020=(a004?a020:0);
  a009=(a009+a020);
  a020=arg[0]? arg[0][8] : 0;
  a021=(a013*a020);
  a021=(-a021);
  a021=(a004?a021:0);
  a021=(a004?a021:0);
  a009=(a009+a021);
  a021=(a014*a019);
  a009=(a009-a021);
  a020=(a020*a016);
  a009=(a009-a020);
  a020=(a018*a017);
  a009=(a009-a020);
  a020=(a004?a002:0);
  a020=(a020+a010);
  a021=arg[0]? arg[0][9] : 0;
  a020=(a020-a021);
  a021=(a006*a020);
  a021=(-a021);
  a021=(a004?a021:0);
  a022=(a003*a001);
  a023=(a022+a017);
  a023=(a023-a019);
  a024=(a003*a023);
  a021=(a021-a024);
  a024=(a015+a021);
  a023=(a006*a023);
  a023=(a004?a023:0);
  a020=(a003*a020);
  a023=(a023-a020);
  a023=(a006*a023);
  a020=(a011*a023);
  a020=(a004?a020:0);
  a020=(a018+a020);
  a024=(a024*a020);
  a020=arg[0]? arg[0][10] : 0;
  a025=(a006*a020);
  a026=arg[1]? arg[1][1] : 0;
  a025=(a025*a026);
  a025=(a004?a025:0);
  a025=(a021+a025);
  a025=(a014*a025);
  a024=(a024-a025);
  a021=(a011*a021);
  a021=(a007+a021);
  a023=(a023*a021);
  a023=(-a023);
  a023=(a004?a023:0);
  a024=(a024+a023);
  a023=(a003*a020);
  a023=(a023*a026);
  a021=-1.;
  a025=(a004?a012:0);
  a025=(a021+a025);
  a023=(a023*a025);
  a024=(a024+a023);
  a023=(a009/a024);
  a025=arg[8]? arg[8][0] : 0;
  a027=(a023*a025);
  a028=(a005*a018);
  a029=(a010*a014);
  a028=(a028+a029);
  a029=(a012*a019);
  a029=(a004?a029:0);
  a028=(a028+a029);
  a029=(a008*a017);
  a029=(a004?a029:0);
  a028=(a028+a029);
  a014=(a005*a014);
  a028=(a028-a014);
  a018=(a010*a018);
  a028=(a028-a018);
  a012=(a012*a017);
  a012=(-a012);
  a012=(a004?a012:0);
  a028=(a028+a012);
  a008=(a008*a019);
  a008=(-a008);
  a008=(a004?a008:0);
  a028=(a028+a008);
  a008=(a028/a024);
  a027=(a027-a008);
  a022=(a022*a013);
  a012=(a013*a017);
  a022=(a022+a012);
  a022=(a004?a022:0);
  a022=(a004?a022:0);
  a017=(a016*a017);
  a022=(a022+a017);
  a017=(a003*a016);
  a017=(a001*a017);
  a022=(a022+a017);
  a017=(a013*a019);
  a017=(-a017);
  a017=(a004?a017:0);
  a017=(a004?a017:0);
  a022=(a022+a017);
  a019=(a016*a019);
  a022=(a022-a019);
  a019=arg[0]? arg[0][11] : 0;
  a019=(a022*a019);
  a002=(a002*a016);
  a017=(a010*a013);
  a017=(a004?a017:0);
  a002=(a002+a017);
  a002=(a004?a002:0);
  a010=(a010*a016);
  a002=(a002+a010);
  a010=(a006*a013);
  a001=(a001*a010);
  a001=(a004?a001:0);
  a001=(a004?a001:0);
  a001=(a004?a001:0);
  a002=(a002+a001);
  a001=(a005*a013);
  a001=(-a001);
  a001=(a004?a001:0);
  a001=(a004?a001:0);
  a002=(a002+a001);
  a005=(a005*a016);
  a002=(a002-a005);
  a005=(a007*a002);
  a001=(a019+a005);
  a010=(a001/a024);
  a017=arg[7]? arg[7][0] : 0;
  a012=(a010*a017);
  a018=(a027*a012);
  a014=arg[0]? arg[0][12] : 0;
  a014=(a022*a014);
  a005=(a014+a005);
  a029=(a005/a024);
  a030=(a029*a017);
  a030=(a030+a021);
  a031=(a027*a030);
  a018=(a018-a031);
  a031=casadi_fabs(a018);
  a032=casadi_inf;
  a033=(a031<a032);
  a034=1.0000000000000000e-14;
  a035=casadi_fabs(a027);
  a036=casadi_fmax(a000,a035);
  a037=casadi_fabs(a030);
  a038=casadi_fabs(a012);
  a039=casadi_fmax(a037,a038);
  a036=casadi_fmax(a036,a039);
  a036=casadi_fmax(a036,a015);
  a039=casadi_fabs(a029);
  a040=casadi_fabs(a010);
  a041=casadi_fmax(a039,a040);
  a036=casadi_fmax(a036,a041);
  a002=(a011*a002);
  a014=(a014+a002);
  a041=(a014/a024);
  a042=(a041*a017);
  a043=casadi_fabs(a042);
  a019=(a019+a002);
  a002=(a019/a024);
  a044=(a002*a017);
  a021=(a021-a044);
  a044=casadi_fabs(a021);
  a045=casadi_fmax(a043,a044);
  a036=casadi_fmax(a036,a045);
  a036=casadi_fmax(a036,a015);
  a045=casadi_fabs(a041);
  a046=casadi_fabs(a002);
  a047=casadi_fmax(a045,a046);
  a036=casadi_fmax(a036,a047);
  a047=casadi_fabs(a023);
  a036=casadi_fmax(a036,a047);
  a036=casadi_fmax(a015,a036);
  a036=casadi_sq(a036);
  a034=(a034*a036);
  a031=(a034<a031);
  a033=(a033&&a031);
  a031=-1.0000000000000001e-09;
  a036=arg[0]? arg[0][13] : 0;
  a048=(a006*a036);
  a049=arg[0]? arg[0][14] : 0;
  a048=(a048*a049);
  a048=(-a048);
  a048=(a004?a048:0);
  a050=(a048/a024);
  a025=(a050*a025);
  a003=(a003*a049);
  a051=(a003*a036);
  a052=(a051/a024);
  a025=(a025+a052);
  a053=arg[4]? arg[4][0] : 0;
  a054=arg[0]? arg[0][15] : 0;
  a054=(a022*a054);
  a055=arg[0]? arg[0][16] : 0;
  a055=(a022*a055);
  a007=(a007*a055);
  a007=(a054-a007);
  a056=arg[0]? arg[0][17] : 0;
  a013=(a004?a013:0);
  a013=(a004?a013:0);
  a013=(a013+a016);
  a056=(a056*a013);
  a056=(a056*a026);
  a007=(a007-a056);
  a056=(a007/a024);
  a016=(a056*a017);
  a016=(a053+a016);
  a057=(a027*a016);
  a058=(a025*a012);
  a058=(a057-a058);
  a018=(a033?a018:0);
  a059=(!a033);
  a059=(a059?a015:0);
  a018=(a018+a059);
  a058=(a058/a018);
  a059=(a058*a027);
  a059=(a025+a059);
  a060=(a025*a030);
  a060=(a060-a057);
  a060=(a060/a018);
  a018=(a060*a027);
  a059=(a059+a018);
  a059=(a031<=a059);
  a033=(a033&&a059);
  a059=(a058*a030);
  a059=(a016+a059);
  a018=(a060*a012);
  a059=(a059+a018);
  a059=(a031<=a059);
  a033=(a033&&a059);
  a059=(a031<=a058);
  a033=(a033&&a059);
  a059=(a058*a029);
  a059=(a056+a059);
  a018=(a060*a010);
  a059=(a059+a018);
  a059=(a031<=a059);
  a033=(a033&&a059);
  a055=(a055*a011);
  a055=(a055-a054);
  a011=(a011*a013);
  a036=(a011*a036);
  a055=(a055+a036);
  a036=(a055/a024);
  a054=(a036*a017);
  a054=(a053+a054);
  a059=(a058*a042);
  a059=(a054-a059);
  a018=(a060*a021);
  a059=(a059+a018);
  a059=(a031<=a059);
  a033=(a033&&a059);
  a059=(a031<=a060);
  a033=(a033&&a059);
  a059=(a058*a041);
  a059=(a036-a059);
  a018=(a060*a002);
  a059=(a059-a018);
  a059=(a031<=a059);
  a033=(a033&&a059);
  a059=(a058*a023);
  a059=(a050+a059);
  a018=(a060*a023);
  a059=(a059+a018);
  a059=(a031<=a059);
  a033=(a033&&a059);
  a058=(a033?a058:0);
  a059=(!a033);
  a018=(a035<a032);
  a035=(a034<a035);
  a018=(a018&&a035);
  a035=(-a027);
  a035=(a018?a035:0);
  a057=(!a018);
  a057=(a057?a015:0);
  a035=(a035+a057);
  a035=(a025/a035);
  a061=(a035*a027);
  a061=(a025+a061);
  a061=(a031<=a061);
  a061=(a018&&a061);
  a062=(a035*a012);
  a062=(a016+a062);
  a062=(a031<=a062);
  a061=(a061&&a062);
  a061=(a061&&a015);
  a062=(a035*a010);
  a062=(a056+a062);
  a062=(a031<=a062);
  a061=(a061&&a062);
  a062=(a035*a021);
  a062=(a054+a062);
  a062=(a031<=a062);
  a061=(a061&&a062);
  a062=(a031<=a035);
  a061=(a061&&a062);
  a062=(a035*a002);
  a062=(a036-a062);
  a062=(a031<=a062);
  a061=(a061&&a062);
  a062=(a035*a023);
  a062=(a050+a062);
  a062=(a031<=a062);
  a061=(a061&&a062);
  a062=(!a061);
  a063=(a027*a010);
  a064=(a027*a029);
  a063=(a063-a064);
  a064=casadi_fabs(a063);
  a065=(a064<a032);
  a064=(a034<a064);
  a065=(a065&&a064);
  a064=(a027*a056);
  a066=(a025*a010);
  a066=(a064-a066);
  a063=(a065?a063:0);
  a067=(!a065);
  a067=(a067?a015:0);
  a063=(a063+a067);
  a066=(a066/a063);
  a067=(a066*a027);
  a067=(a025+a067);
  a068=(a025*a029);
  a068=(a068-a064);
  a068=(a068/a063);
  a063=(a068*a027);
  a067=(a067+a063);
  a067=(a031<=a067);
  a065=(a065&&a067);
  a067=(a066*a030);
  a067=(a016+a067);
  a063=(a068*a012);
  a067=(a067+a063);
  a067=(a031<=a067);
  a065=(a065&&a067);
  a067=(a031<=a066);
  a065=(a065&&a067);
  a067=(a066*a029);
  a067=(a056+a067);
  a063=(a068*a010);
  a067=(a067+a063);
  a067=(a031<=a067);
  a065=(a065&&a067);
  a067=(a066*a042);
  a067=(a054-a067);
  a063=(a068*a021);
  a067=(a067+a063);
  a067=(a031<=a067);
  a065=(a065&&a067);
  a067=(a031<=a068);
  a065=(a065&&a067);
  a067=(a066*a041);
  a067=(a036-a067);
  a063=(a068*a002);
  a067=(a067-a063);
  a067=(a031<=a067);
  a065=(a065&&a067);
  a067=(a066*a023);
  a067=(a050+a067);
  a063=(a068*a023);
  a067=(a067+a063);
  a067=(a031<=a067);
  a065=(a065&&a067);
  a066=(a065?a066:0);
  a067=(!a065);
  a063=(a027*a021);
  a064=(a027*a042);
  a063=(a063+a064);
  a064=casadi_fabs(a063);
  a069=(a064<a032);
  a064=(a034<a064);
  a069=(a069&&a064);
  a064=(a027*a054);
  a070=(a025*a021);
  a070=(a064-a070);
  a063=(a069?a063:0);
  a071=(!a069);
  a071=(a071?a015:0);
  a063=(a063+a071);
  a070=(a070/a063);
  a071=(a070*a027);
  a071=(a025+a071);
  a072=(a025*a042);
  a072=(a072+a064);
  a072=(a072/a063);
  a063=(a072*a027);
  a071=(a071-a063);
  a071=(a031<=a071);
  a069=(a069&&a071);
  a071=(a070*a030);
  a071=(a016+a071);
  a063=(a072*a012);
  a071=(a071-a063);
  a071=(a031<=a071);
  a069=(a069&&a071);
  a071=(a031<=a070);
  a069=(a069&&a071);
  a071=(a070*a029);
  a071=(a056+a071);
  a063=(a072*a010);
  a071=(a071-a063);
  a071=(a031<=a071);
  a069=(a069&&a071);
  a071=(a070*a042);
  a071=(a054-a071);
  a063=(a072*a021);
  a071=(a071-a063);
  a071=(a031<=a071);
  a069=(a069&&a071);
  a071=(-a072);
  a063=(a031<=a071);
  a069=(a069&&a063);
  a063=(a070*a041);
  a063=(a036-a063);
  a064=(a072*a002);
  a063=(a063+a064);
  a063=(a031<=a063);
  a069=(a069&&a063);
  a063=(a070*a023);
  a063=(a050+a063);
  a072=(a072*a023);
  a063=(a063-a072);
  a063=(a031<=a063);
  a069=(a069&&a063);
  a070=(a069?a070:0);
  a063=(!a069);
  a072=(a018?a027:0);
  a072=(a072+a057);
  a072=(a025/a072);
  a057=(a072*a027);
  a057=(a025-a057);
  a057=(a031<=a057);
  a018=(a018&&a057);
  a057=(a072*a030);
  a057=(a016-a057);
  a057=(a031<=a057);
  a018=(a018&&a057);
  a057=(-a072);
  a064=(a031<=a057);
  a018=(a018&&a064);
  a064=(a072*a029);
  a064=(a056-a064);
  a064=(a031<=a064);
  a018=(a018&&a064);
  a064=(a072*a042);
  a064=(a054+a064);
  a064=(a031<=a064);
  a018=(a018&&a064);
  a018=(a018&&a015);
  a064=(a072*a041);
  a064=(a036+a064);
  a064=(a031<=a064);
  a018=(a018&&a064);
  a072=(a072*a023);
  a072=(a050-a072);
  a072=(a031<=a072);
  a018=(a018&&a072);
  a057=(a018?a057:0);
  a072=(!a018);
  a064=(a027*a041);
  a073=(a027*a002);
  a064=(a064-a073);
  a073=casadi_fabs(a064);
  a074=(a073<a032);
  a073=(a034<a073);
  a074=(a074&&a073);
  a073=(a027*a036);
  a075=(a025*a002);
  a075=(a073+a075);
  a064=(a074?a064:0);
  a076=(!a074);
  a076=(a076?a015:0);
  a064=(a064+a076);
  a075=(a075/a064);
  a076=(a075*a027);
  a076=(a025+a076);
  a077=(a025*a041);
  a077=(a077+a073);
  a077=(a077/a064);
  a064=(a077*a027);
  a076=(a076-a064);
  a076=(a031<=a076);
  a074=(a074&&a076);
  a076=(a075*a030);
  a076=(a016+a076);
  a064=(a077*a012);
  a076=(a076-a064);
  a076=(a031<=a076);
  a074=(a074&&a076);
  a076=(a031<=a075);
  a074=(a074&&a076);
  a076=(a075*a029);
  a076=(a056+a076);
  a064=(a077*a010);
  a076=(a076-a064);
  a076=(a031<=a076);
  a074=(a074&&a076);
  a076=(a075*a042);
  a076=(a054-a076);
  a064=(a077*a021);
  a076=(a076-a064);
  a076=(a031<=a076);
  a074=(a074&&a076);
  a076=(-a077);
  a064=(a031<=a076);
  a074=(a074&&a064);
  a064=(a075*a041);
  a064=(a036-a064);
  a073=(a077*a002);
  a064=(a064+a073);
  a064=(a031<=a064);
  a074=(a074&&a064);
  a064=(a075*a023);
  a064=(a050+a064);
  a077=(a077*a023);
  a064=(a064-a077);
  a064=(a031<=a064);
  a074=(a074&&a064);
  a075=(a074?a075:0);
  a064=(!a074);
  a077=(a034<a000);
  a077=(a015&&a077);
  a073=(a027*a050);
  a078=(a025*a023);
  a079=(a073-a078);
  a080=(!a077);
  a080=(a080?a015:0);
  a079=(a079/a080);
  a081=(a079*a027);
  a081=(a025+a081);
  a078=(a078-a073);
  a078=(a078/a080);
  a080=(a078*a027);
  a081=(a081+a080);
  a081=(a031<=a081);
  a077=(a077&&a081);
  a081=(a079*a030);
  a081=(a016+a081);
  a080=(a078*a012);
  a081=(a081+a080);
  a081=(a031<=a081);
  a077=(a077&&a081);
  a081=(a031<=a079);
  a077=(a077&&a081);
  a081=(a079*a029);
  a081=(a056+a081);
  a080=(a078*a010);
  a081=(a081+a080);
  a081=(a031<=a081);
  a077=(a077&&a081);
  a081=(a079*a042);
  a081=(a054-a081);
  a080=(a078*a021);
  a081=(a081+a080);
  a081=(a031<=a081);
  a077=(a077&&a081);
  a081=(a031<=a078);
  a077=(a077&&a081);
  a081=(a079*a041);
  a081=(a036-a081);
  a080=(a078*a002);
  a081=(a081-a080);
  a081=(a031<=a081);
  a077=(a077&&a081);
  a081=(a079*a023);
  a081=(a050+a081);
  a080=(a078*a023);
  a081=(a081+a080);
  a081=(a031<=a081);
  a077=(a077&&a081);
  a079=(a077?a079:0);
  a081=(!a077);
  a080=(a038<a032);
  a038=(a034<a038);
  a080=(a080&&a038);
  a038=(-a012);
  a038=(a080?a038:0);
  a073=(!a080);
  a073=(a073?a015:0);
  a038=(a038+a073);
  a038=(a016/a038);
  a073=(a038*a027);
  a073=(a025+a073);
  a073=(a031<=a073);
  a080=(a080&&a073);
  a073=(a038*a012);
  a073=(a016+a073);
  a073=(a031<=a073);
  a080=(a080&&a073);
  a080=(a080&&a015);
  a073=(a038*a010);
  a073=(a056+a073);
  a073=(a031<=a073);
  a080=(a080&&a073);
  a073=(a038*a021);
  a073=(a054+a073);
  a073=(a031<=a073);
  a080=(a080&&a073);
  a073=(a031<=a038);
  a080=(a080&&a073);
  a073=(a038*a002);
  a073=(a036-a073);
  a073=(a031<=a073);
  a080=(a080&&a073);
  a073=(a038*a023);
  a073=(a050+a073);
  a073=(a031<=a073);
  a080=(a080&&a073);
  a073=(!a080);
  a082=(a030*a010);
  a083=(a012*a029);
  a082=(a082-a083);
  a083=casadi_fabs(a082);
  a084=(a083<a032);
  a083=(a034<a083);
  a084=(a084&&a083);
  a083=(a012*a056);
  a085=(a016*a010);
  a083=(a083-a085);
  a082=(a084?a082:0);
  a085=(!a084);
  a085=(a085?a015:0);
  a082=(a082+a085);
  a083=(a083/a082);
  a085=(a083*a027);
  a085=(a025+a085);
  a086=(a016*a029);
  a087=(a030*a056);
  a086=(a086-a087);
  a086=(a086/a082);
  a082=(a086*a027);
  a085=(a085+a082);
  a085=(a031<=a085);
  a084=(a084&&a085);
  a085=(a083*a030);
  a085=(a016+a085);
  a082=(a086*a012);
  a085=(a085+a082);
  a085=(a031<=a085);
  a084=(a084&&a085);
  a085=(a031<=a083);
  a084=(a084&&a085);
  a085=(a083*a029);
  a085=(a056+a085);
  a082=(a086*a010);
  a085=(a085+a082);
  a085=(a031<=a085);
  a084=(a084&&a085);
  a085=(a083*a042);
  a085=(a054-a085);
  a082=(a086*a021);
  a085=(a085+a082);
  a085=(a031<=a085);
  a084=(a084&&a085);
  a085=(a031<=a086);
  a084=(a084&&a085);
  a085=(a083*a041);
  a085=(a036-a085);
  a082=(a086*a002);
  a085=(a085-a082);
  a085=(a031<=a085);
  a084=(a084&&a085);
  a085=(a083*a023);
  a085=(a050+a085);
  a082=(a086*a023);
  a085=(a085+a082);
  a085=(a031<=a085);
  a084=(a084&&a085);
  a083=(a084?a083:0);
  a085=(!a084);
  a082=(a030*a021);
  a087=(a012*a042);
  a082=(a082+a087);
  a087=casadi_fabs(a082);
  a088=(a087<a032);
  a087=(a034<a087);
  a088=(a088&&a087);
  a087=(a012*a054);
  a089=(a016*a021);
  a087=(a087-a089);
  a082=(a088?a082:0);
  a089=(!a088);
  a089=(a089?a015:0);
  a082=(a082+a089);
  a087=(a087/a082);
  a089=(a087*a027);
  a089=(a025+a089);
  a090=(a016*a042);
  a091=(a030*a054);
  a090=(a090+a091);
  a090=(a090/a082);
  a082=(a090*a027);
  a089=(a089-a082);
  a089=(a031<=a089);
  a088=(a088&&a089);
  a089=(a087*a030);
  a089=(a016+a089);
  a082=(a090*a012);
  a089=(a089-a082);
  a089=(a031<=a089);
  a088=(a088&&a089);
  a089=(a031<=a087);
  a088=(a088&&a089);
  a089=(a087*a029);
  a089=(a056+a089);
  a082=(a090*a010);
  a089=(a089-a082);
  a089=(a031<=a089);
  a088=(a088&&a089);
  a089=(a087*a042);
  a089=(a054-a089);
  a082=(a090*a021);
  a089=(a089-a082);
  a089=(a031<=a089);
  a088=(a088&&a089);
  a089=(-a090);
  a082=(a031<=a089);
  a088=(a088&&a082);
  a082=(a087*a041);
  a082=(a036-a082);
  a091=(a090*a002);
  a082=(a082+a091);
  a082=(a031<=a082);
  a088=(a088&&a082);
  a082=(a087*a023);
  a082=(a050+a082);
  a090=(a090*a023);
  a082=(a082-a090);
  a082=(a031<=a082);
  a088=(a088&&a082);
  a087=(a088?a087:0);
  a082=(!a088);
  a090=(a037<a032);
  a037=(a034<a037);
  a090=(a090&&a037);
  a037=(a090?a030:0);
  a091=(!a090);
  a091=(a091?a015:0);
  a037=(a037+a091);
  a037=(a016/a037);
  a091=(a037*a027);
  a091=(a025-a091);
  a091=(a031<=a091);
  a090=(a090&&a091);
  a091=(a037*a030);
  a091=(a016-a091);
  a091=(a031<=a091);
  a090=(a090&&a091);
  a091=(-a037);
  a092=(a031<=a091);
  a090=(a090&&a092);
  a092=(a037*a029);
  a092=(a056-a092);
  a092=(a031<=a092);
  a090=(a090&&a092);
  a092=(a037*a042);
  a092=(a054+a092);
  a092=(a031<=a092);
  a090=(a090&&a092);
  a090=(a090&&a015);
  a092=(a037*a041);
  a092=(a036+a092);
  a092=(a031<=a092);
  a090=(a090&&a092);
  a037=(a037*a023);
  a037=(a050-a037);
  a037=(a031<=a037);
  a090=(a090&&a037);
  a091=(a090?a091:0);
  a037=(!a090);
  a092=(a012*a041);
  a093=(a030*a002);
  a092=(a092-a093);
  a093=casadi_fabs(a092);
  a094=(a093<a032);
  a093=(a034<a093);
  a094=(a094&&a093);
  a093=(a012*a036);
  a095=(a016*a002);
  a093=(a093+a095);
  a092=(a094?a092:0);
  a095=(!a094);
  a095=(a095?a015:0);
  a092=(a092+a095);
  a093=(a093/a092);
  a095=(a093*a027);
  a095=(a025+a095);
  a096=(a016*a041);
  a097=(a030*a036);
  a096=(a096+a097);
  a096=(a096/a092);
  a092=(a096*a027);
  a095=(a095-a092);
  a095=(a031<=a095);
  a094=(a094&&a095);
  a095=(a093*a030);
  a095=(a016+a095);
  a092=(a096*a012);
  a095=(a095-a092);
  a095=(a031<=a095);
  a094=(a094&&a095);
  a095=(a031<=a093);
  a094=(a094&&a095);
  a095=(a093*a029);
  a095=(a056+a095);
  a092=(a096*a010);
  a095=(a095-a092);
  a095=(a031<=a095);
  a094=(a094&&a095);
  a095=(a093*a042);
  a095=(a054-a095);
  a092=(a096*a021);
  a095=(a095-a092);
  a095=(a031<=a095);
  a094=(a094&&a095);
  a095=(-a096);
  a092=(a031<=a095);
  a094=(a094&&a092);
  a092=(a093*a041);
  a092=(a036-a092);
  a097=(a096*a002);
  a092=(a092+a097);
  a092=(a031<=a092);
  a094=(a094&&a092);
  a092=(a093*a023);
  a092=(a050+a092);
  a096=(a096*a023);
  a092=(a092-a096);
  a092=(a031<=a092);
  a094=(a094&&a092);
  a093=(a094?a093:0);
  a092=(!a094);
  a096=(a030*a023);
  a097=(a012*a023);
  a096=(a096-a097);
  a097=casadi_fabs(a096);
  a098=(a097<a032);
  a097=(a034<a097);
  a098=(a098&&a097);
  a097=(a012*a050);
  a099=(a016*a023);
  a097=(a097-a099);
  a096=(a098?a096:0);
  a100=(!a098);
  a100=(a100?a015:0);
  a096=(a096+a100);
  a097=(a097/a096);
  a100=(a097*a027);
  a100=(a025+a100);
  a101=(a030*a050);
  a099=(a099-a101);
  a099=(a099/a096);
  a096=(a099*a027);
  a100=(a100+a096);
  a100=(a031<=a100);
  a098=(a098&&a100);
  a100=(a097*a030);
  a100=(a016+a100);
  a096=(a099*a012);
  a100=(a100+a096);
  a100=(a031<=a100);
  a098=(a098&&a100);
  a100=(a031<=a097);
  a098=(a098&&a100);
  a100=(a097*a029);
  a100=(a056+a100);
  a096=(a099*a010);
  a100=(a100+a096);
  a100=(a031<=a100);
  a098=(a098&&a100);
  a100=(a097*a042);
  a100=(a054-a100);
  a096=(a099*a021);
  a100=(a100+a096);
  a100=(a031<=a100);
  a098=(a098&&a100);
  a100=(a031<=a099);
  a098=(a098&&a100);
  a100=(a097*a041);
  a100=(a036-a100);
  a096=(a099*a002);
  a100=(a100-a096);
  a100=(a031<=a100);
  a098=(a098&&a100);
  a100=(a097*a023);
  a100=(a050+a100);
  a096=(a099*a023);
  a100=(a100+a096);
  a100=(a031<=a100);
  a098=(a098&&a100);
  a097=(a098?a097:0);
  a100=(!a098);
  a096=(a040<a032);
  a040=(a034<a040);
  a096=(a096&&a040);
  a040=(a096?a010:0);
  a101=(!a096);
  a101=(a101?a015:0);
  a040=(a040+a101);
  a040=(a056/a040);
  a101=(a040*a027);
  a101=(a025-a101);
  a101=(a031<=a101);
  a096=(a096&&a101);
  a101=(a040*a012);
  a101=(a016-a101);
  a101=(a031<=a101);
  a096=(a096&&a101);
  a096=(a096&&a015);
  a101=(a040*a010);
  a101=(a056-a101);
  a101=(a031<=a101);
  a096=(a096&&a101);
  a101=(a040*a021);
  a101=(a054-a101);
  a101=(a031<=a101);
  a096=(a096&&a101);
  a101=(-a040);
  a102=(a031<=a101);
  a096=(a096&&a102);
  a102=(a040*a002);
  a102=(a036+a102);
  a102=(a031<=a102);
  a096=(a096&&a102);
  a040=(a040*a023);
  a040=(a050-a040);
  a040=(a031<=a040);
  a096=(a096&&a040);
  a040=(!a096);
  a102=(a044<a032);
  a044=(a034<a044);
  a102=(a102&&a044);
  a044=(a102?a021:0);
  a103=(!a102);
  a103=(a103?a015:0);
  a044=(a044+a103);
  a044=(a054/a044);
  a103=(a044*a027);
  a103=(a025-a103);
  a103=(a031<=a103);
  a102=(a102&&a103);
  a103=(a044*a012);
  a103=(a016-a103);
  a103=(a031<=a103);
  a102=(a102&&a103);
  a102=(a102&&a015);
  a103=(a044*a010);
  a103=(a056-a103);
  a103=(a031<=a103);
  a102=(a102&&a103);
  a103=(a044*a021);
  a103=(a054-a103);
  a103=(a031<=a103);
  a102=(a102&&a103);
  a103=(-a044);
  a104=(a031<=a103);
  a102=(a102&&a104);
  a104=(a044*a002);
  a104=(a036+a104);
  a104=(a031<=a104);
  a102=(a102&&a104);
  a044=(a044*a023);
  a044=(a050-a044);
  a044=(a031<=a044);
  a102=(a102&&a044);
  a044=(!a102);
  a104=(a034<a015);
  a104=(a015&&a104);
  a105=(a031<=a025);
  a104=(a104&&a105);
  a105=(a031<=a016);
  a104=(a104&&a105);
  a104=(a104&&a015);
  a105=(a031<=a056);
  a104=(a104&&a105);
  a105=(a031<=a054);
  a104=(a104&&a105);
  a104=(a104&&a015);
  a105=(a031<=a036);
  a104=(a104&&a105);
  a105=(a031<=a050);
  a104=(a104&&a105);
  a105=(!a104);
  a106=(a046<a032);
  a046=(a034<a046);
  a106=(a106&&a046);
  a046=(-a002);
  a046=(a106?a046:0);
  a107=(!a106);
  a107=(a107?a015:0);
  a046=(a046+a107);
  a046=(a036/a046);
  a107=(a046*a027);
  a107=(a025-a107);
  a107=(a031<=a107);
  a106=(a106&&a107);
  a107=(a046*a012);
  a107=(a016-a107);
  a107=(a031<=a107);
  a106=(a106&&a107);
  a106=(a106&&a015);
  a107=(a046*a010);
  a107=(a056-a107);
  a107=(a031<=a107);
  a106=(a106&&a107);
  a107=(a046*a021);
  a107=(a054-a107);
  a107=(a031<=a107);
  a106=(a106&&a107);
  a107=(-a046);
  a108=(a031<=a107);
  a106=(a106&&a108);
  a108=(a046*a002);
  a108=(a036+a108);
  a108=(a031<=a108);
  a106=(a106&&a108);
  a046=(a046*a023);
  a046=(a050-a046);
  a046=(a031<=a046);
  a106=(a106&&a046);
  a046=(!a106);
  a108=(a047<a032);
  a047=(a034<a047);
  a108=(a108&&a047);
  a047=(a108?a023:0);
  a109=(!a108);
  a109=(a109?a015:0);
  a047=(a047+a109);
  a047=(a050/a047);
  a110=(a047*a027);
  a110=(a025-a110);
  a110=(a031<=a110);
  a110=(a108&&a110);
  a111=(a047*a012);
  a111=(a016-a111);
  a111=(a031<=a111);
  a110=(a110&&a111);
  a110=(a110&&a015);
  a111=(a047*a010);
  a111=(a056-a111);
  a111=(a031<=a111);
  a110=(a110&&a111);
  a111=(a047*a021);
  a111=(a054-a111);
  a111=(a031<=a111);
  a110=(a110&&a111);
  a111=(-a047);
  a112=(a031<=a111);
  a110=(a110&&a112);
  a112=(a047*a002);
  a112=(a036+a112);
  a112=(a031<=a112);
  a110=(a110&&a112);
  a047=(a047*a023);
  a047=(a050-a047);
  a047=(a031<=a047);
  a110=(a110&&a047);
  a047=(!a110);
  a112=(a029*a021);
  a113=(a010*a042);
  a112=(a112+a113);
  a113=casadi_fabs(a112);
  a114=(a113<a032);
  a113=(a034<a113);
  a114=(a114&&a113);
  a113=(a010*a054);
  a115=(a056*a021);
  a113=(a113-a115);
  a112=(a114?a112:0);
  a115=(!a114);
  a115=(a115?a015:0);
  a112=(a112+a115);
  a113=(a113/a112);
  a115=(a113*a027);
  a115=(a025+a115);
  a116=(a056*a042);
  a117=(a029*a054);
  a116=(a116+a117);
  a116=(a116/a112);
  a112=(a116*a027);
  a115=(a115-a112);
  a115=(a031<=a115);
  a114=(a114&&a115);
  a115=(a113*a030);
  a115=(a016+a115);
  a112=(a116*a012);
  a115=(a115-a112);
  a115=(a031<=a115);
  a114=(a114&&a115);
  a115=(a031<=a113);
  a114=(a114&&a115);
  a115=(a113*a029);
  a115=(a056+a115);
  a112=(a116*a010);
  a115=(a115-a112);
  a115=(a031<=a115);
  a114=(a114&&a115);
  a115=(a113*a042);
  a115=(a054-a115);
  a112=(a116*a021);
  a115=(a115-a112);
  a115=(a031<=a115);
  a114=(a114&&a115);
  a115=(-a116);
  a112=(a031<=a115);
  a114=(a114&&a112);
  a112=(a113*a041);
  a112=(a036-a112);
  a117=(a116*a002);
  a112=(a112+a117);
  a112=(a031<=a112);
  a114=(a114&&a112);
  a112=(a113*a023);
  a112=(a050+a112);
  a116=(a116*a023);
  a112=(a112-a116);
  a112=(a031<=a112);
  a114=(a114&&a112);
  a113=(a114?a113:0);
  a112=(!a114);
  a116=(a039<a032);
  a039=(a034<a039);
  a116=(a116&&a039);
  a039=(a116?a029:0);
  a117=(!a116);
  a117=(a117?a015:0);
  a039=(a039+a117);
  a039=(a056/a039);
  a117=(a039*a027);
  a117=(a025-a117);
  a117=(a031<=a117);
  a116=(a116&&a117);
  a117=(a039*a030);
  a117=(a016-a117);
  a117=(a031<=a117);
  a116=(a116&&a117);
  a117=(-a039);
  a118=(a031<=a117);
  a116=(a116&&a118);
  a118=(a039*a029);
  a118=(a056-a118);
  a118=(a031<=a118);
  a116=(a116&&a118);
  a118=(a039*a042);
  a118=(a054+a118);
  a118=(a031<=a118);
  a116=(a116&&a118);
  a116=(a116&&a015);
  a118=(a039*a041);
  a118=(a036+a118);
  a118=(a031<=a118);
  a116=(a116&&a118);
  a039=(a039*a023);
  a039=(a050-a039);
  a039=(a031<=a039);
  a116=(a116&&a039);
  a117=(a116?a117:0);
  a039=(!a116);
  a118=(a010*a041);
  a119=(a029*a002);
  a118=(a118-a119);
  a119=casadi_fabs(a118);
  a120=(a119<a032);
  a119=(a034<a119);
  a120=(a120&&a119);
  a119=(a010*a036);
  a121=(a056*a002);
  a119=(a119+a121);
  a118=(a120?a118:0);
  a121=(!a120);
  a121=(a121?a015:0);
  a118=(a118+a121);
  a119=(a119/a118);
  a121=(a119*a027);
  a121=(a025+a121);
  a122=(a056*a041);
  a123=(a029*a036);
  a122=(a122+a123);
  a122=(a122/a118);
  a118=(a122*a027);
  a121=(a121-a118);
  a121=(a031<=a121);
  a120=(a120&&a121);
  a121=(a119*a030);
  a121=(a016+a121);
  a118=(a122*a012);
  a121=(a121-a118);
  a121=(a031<=a121);
  a120=(a120&&a121);
  a121=(a031<=a119);
  a120=(a120&&a121);
  a121=(a119*a029);
  a121=(a056+a121);
  a118=(a122*a010);
  a121=(a121-a118);
  a121=(a031<=a121);
  a120=(a120&&a121);
  a121=(a119*a042);
  a121=(a054-a121);
  a118=(a122*a021);
  a121=(a121-a118);
  a121=(a031<=a121);
  a120=(a120&&a121);
  a121=(-a122);
  a118=(a031<=a121);
  a120=(a120&&a118);
  a118=(a119*a041);
  a118=(a036-a118);
  a123=(a122*a002);
  a118=(a118+a123);
  a118=(a031<=a118);
  a120=(a120&&a118);
  a118=(a119*a023);
  a118=(a050+a118);
  a122=(a122*a023);
  a118=(a118-a122);
  a118=(a031<=a118);
  a120=(a120&&a118);
  a119=(a120?a119:0);
  a118=(!a120);
  a122=(a029*a023);
  a123=(a010*a023);
  a122=(a122-a123);
  a123=casadi_fabs(a122);
  a124=(a123<a032);
  a123=(a034<a123);
  a124=(a124&&a123);
  a123=(a010*a050);
  a125=(a056*a023);
  a123=(a123-a125);
  a122=(a124?a122:0);
  a126=(!a124);
  a126=(a126?a015:0);
  a122=(a122+a126);
  a123=(a123/a122);
  a126=(a123*a027);
  a126=(a025+a126);
  a127=(a029*a050);
  a125=(a125-a127);
  a125=(a125/a122);
  a122=(a125*a027);
  a126=(a126+a122);
  a126=(a031<=a126);
  a124=(a124&&a126);
  a126=(a123*a030);
  a126=(a016+a126);
  a122=(a125*a012);
  a126=(a126+a122);
  a126=(a031<=a126);
  a124=(a124&&a126);
  a126=(a031<=a123);
  a124=(a124&&a126);
  a126=(a123*a029);
  a126=(a056+a126);
  a122=(a125*a010);
  a126=(a126+a122);
  a126=(a031<=a126);
  a124=(a124&&a126);
  a126=(a123*a042);
  a126=(a054-a126);
  a122=(a125*a021);
  a126=(a126+a122);
  a126=(a031<=a126);
  a124=(a124&&a126);
  a126=(a031<=a125);
  a124=(a124&&a126);
  a126=(a123*a041);
  a126=(a036-a126);
  a122=(a125*a002);
  a126=(a126-a122);
  a126=(a031<=a126);
  a124=(a124&&a126);
  a126=(a123*a023);
  a126=(a050+a126);
  a122=(a125*a023);
  a126=(a126+a122);
  a126=(a031<=a126);
  a124=(a124&&a126);
  a123=(a124?a123:0);
  a126=(!a124);
  a122=(a043<a032);
  a043=(a034<a043);
  a122=(a122&&a043);
  a043=(-a042);
  a043=(a122?a043:0);
  a127=(!a122);
  a127=(a127?a015:0);
  a043=(a043+a127);
  a043=(a054/a043);
  a127=(a043*a027);
  a127=(a025-a127);
  a127=(a031<=a127);
  a122=(a122&&a127);
  a127=(a043*a030);
  a127=(a016-a127);
  a127=(a031<=a127);
  a122=(a122&&a127);
  a127=(-a043);
  a128=(a031<=a127);
  a122=(a122&&a128);
  a128=(a043*a029);
  a128=(a056-a128);
  a128=(a031<=a128);
  a122=(a122&&a128);
  a128=(a043*a042);
  a128=(a054+a128);
  a128=(a031<=a128);
  a122=(a122&&a128);
  a122=(a122&&a015);
  a128=(a043*a041);
  a128=(a036+a128);
  a128=(a031<=a128);
  a122=(a122&&a128);
  a043=(a043*a023);
  a043=(a050-a043);
  a043=(a031<=a043);
  a122=(a122&&a043);
  a127=(a122?a127:0);
  a043=(!a122);
  a128=(a042*a002);
  a129=(a021*a041);
  a128=(a128+a129);
  a129=casadi_fabs(a128);
  a130=(a129<a032);
  a129=(a034<a129);
  a130=(a130&&a129);
  a129=(a021*a036);
  a131=(a054*a002);
  a129=(a129+a131);
  a128=(a130?a128:0);
  a131=(!a130);
  a131=(a131?a015:0);
  a128=(a128+a131);
  a129=(a129/a128);
  a131=(a129*a027);
  a131=(a025+a131);
  a132=(a042*a036);
  a133=(a054*a041);
  a132=(a132-a133);
  a132=(a132/a128);
  a128=(a132*a027);
  a131=(a131+a128);
  a131=(a031<=a131);
  a130=(a130&&a131);
  a131=(a129*a030);
  a131=(a016+a131);
  a128=(a132*a012);
  a131=(a131+a128);
  a131=(a031<=a131);
  a130=(a130&&a131);
  a131=(a031<=a129);
  a130=(a130&&a131);
  a131=(a129*a029);
  a131=(a056+a131);
  a128=(a132*a010);
  a131=(a131+a128);
  a131=(a031<=a131);
  a130=(a130&&a131);
  a131=(a129*a042);
  a131=(a054-a131);
  a128=(a132*a021);
  a131=(a131+a128);
  a131=(a031<=a131);
  a130=(a130&&a131);
  a131=(a031<=a132);
  a130=(a130&&a131);
  a131=(a129*a041);
  a131=(a036-a131);
  a128=(a132*a002);
  a131=(a131-a128);
  a131=(a031<=a131);
  a130=(a130&&a131);
  a131=(a129*a023);
  a131=(a050+a131);
  a128=(a132*a023);
  a131=(a131+a128);
  a131=(a031<=a131);
  a130=(a130&&a131);
  a129=(a130?a129:0);
  a131=(!a130);
  a128=(a042*a023);
  a133=(a021*a023);
  a128=(a128+a133);
  a133=casadi_fabs(a128);
  a134=(a133<a032);
  a133=(a034<a133);
  a134=(a134&&a133);
  a133=(a021*a050);
  a135=(a054*a023);
  a133=(a133-a135);
  a128=(-a128);
  a128=(a134?a128:0);
  a136=(!a134);
  a136=(a136?a015:0);
  a128=(a128+a136);
  a133=(a133/a128);
  a136=(a133*a027);
  a136=(a025+a136);
  a137=(a042*a050);
  a135=(a135+a137);
  a135=(a135/a128);
  a128=(a135*a027);
  a136=(a136+a128);
  a136=(a031<=a136);
  a134=(a134&&a136);
  a136=(a133*a030);
  a136=(a016+a136);
  a128=(a135*a012);
  a136=(a136+a128);
  a136=(a031<=a136);
  a134=(a134&&a136);
  a136=(a031<=a133);
  a134=(a134&&a136);
  a136=(a133*a029);
  a136=(a056+a136);
  a128=(a135*a010);
  a136=(a136+a128);
  a136=(a031<=a136);
  a134=(a134&&a136);
  a136=(a133*a042);
  a136=(a054-a136);
  a128=(a135*a021);
  a136=(a136+a128);
  a136=(a031<=a136);
  a134=(a134&&a136);
  a136=(a031<=a135);
  a134=(a134&&a136);
  a136=(a133*a041);
  a136=(a036-a136);
  a128=(a135*a002);
  a136=(a136-a128);
  a136=(a031<=a136);
  a134=(a134&&a136);
  a136=(a133*a023);
  a136=(a050+a136);
  a128=(a135*a023);
  a136=(a136+a128);
  a136=(a031<=a136);
  a134=(a134&&a136);
  a133=(a134?a133:0);
  a136=(!a134);
  a128=(a045<a032);
  a045=(a034<a045);
  a128=(a128&&a045);
  a045=(a128?a041:0);
  a137=(!a128);
  a137=(a137?a015:0);
  a045=(a045+a137);
  a045=(a036/a045);
  a137=(a045*a027);
  a137=(a025+a137);
  a137=(a031<=a137);
  a128=(a128&&a137);
  a137=(a045*a030);
  a137=(a016+a137);
  a137=(a031<=a137);
  a128=(a128&&a137);
  a137=(a031<=a045);
  a128=(a128&&a137);
  a137=(a045*a029);
  a137=(a056+a137);
  a137=(a031<=a137);
  a128=(a128&&a137);
  a137=(a045*a042);
  a137=(a054-a137);
  a137=(a031<=a137);
  a128=(a128&&a137);
  a128=(a128&&a015);
  a137=(a045*a041);
  a137=(a036-a137);
  a137=(a031<=a137);
  a128=(a128&&a137);
  a137=(a045*a023);
  a137=(a050+a137);
  a137=(a031<=a137);
  a128=(a128&&a137);
  a045=(a128?a045:0);
  a137=(!a128);
  a138=(-a023);
  a138=(a108?a138:0);
  a138=(a138+a109);
  a138=(a050/a138);
  a109=(a138*a027);
  a109=(a025+a109);
  a109=(a031<=a109);
  a108=(a108&&a109);
  a109=(a138*a030);
  a109=(a016+a109);
  a109=(a031<=a109);
  a108=(a108&&a109);
  a109=(a031<=a138);
  a108=(a108&&a109);
  a109=(a138*a029);
  a109=(a056+a109);
  a109=(a031<=a109);
  a108=(a108&&a109);
  a109=(a138*a042);
  a109=(a054-a109);
  a109=(a031<=a109);
  a108=(a108&&a109);
  a108=(a108&&a015);
  a109=(a138*a041);
  a109=(a036-a109);
  a109=(a031<=a109);
  a108=(a108&&a109);
  a109=(a138*a023);
  a109=(a050+a109);
  a109=(a031<=a109);
  a108=(a108&&a109);
  a138=(a108?a138:0);
  a109=(!a108);
  a139=(a002*a023);
  a140=(a041*a023);
  a139=(a139-a140);
  a140=casadi_fabs(a139);
  a141=(a140<a032);
  a034=(a034<a140);
  a141=(a141&&a034);
  a034=(a002*a050);
  a140=(a036*a023);
  a034=(a034+a140);
  a139=(a141?a139:0);
  a142=(!a141);
  a142=(a142?a015:0);
  a139=(a139+a142);
  a034=(a034/a139);
  a142=(a034*a027);
  a025=(a025-a142);
  a142=(a041*a050);
  a140=(a140+a142);
  a140=(a140/a139);
  a027=(a140*a027);
  a025=(a025+a027);
  a025=(a031<=a025);
  a141=(a141&&a025);
  a030=(a034*a030);
  a016=(a016-a030);
  a012=(a140*a012);
  a016=(a016+a012);
  a016=(a031<=a016);
  a141=(a141&&a016);
  a016=(-a034);
  a012=(a031<=a016);
  a141=(a141&&a012);
  a012=(a034*a029);
  a012=(a056-a012);
  a030=(a140*a010);
  a012=(a012+a030);
  a012=(a031<=a012);
  a141=(a141&&a012);
  a042=(a034*a042);
  a054=(a054+a042);
  a021=(a140*a021);
  a054=(a054+a021);
  a054=(a031<=a054);
  a141=(a141&&a054);
  a054=(a031<=a140);
  a141=(a141&&a054);
  a054=(a034*a041);
  a054=(a036+a054);
  a021=(a140*a002);
  a054=(a054-a021);
  a054=(a031<=a054);
  a141=(a141&&a054);
  a034=(a034*a023);
  a034=(a050-a034);
  a054=(a140*a023);
  a034=(a034+a054);
  a034=(a031<=a034);
  a141=(a141&&a034);
  a016=(a141?a016:0);
  a016=(a109?a016:0);
  a138=(a138+a016);
  a138=(a137?a138:0);
  a045=(a045+a138);
  a045=(a136?a045:0);
  a133=(a133+a045);
  a133=(a131?a133:0);
  a129=(a129+a133);
  a129=(a043?a129:0);
  a127=(a127+a129);
  a127=(a126?a127:0);
  a123=(a123+a127);
  a123=(a118?a123:0);
  a119=(a119+a123);
  a119=(a039?a119:0);
  a117=(a117+a119);
  a117=(a112?a117:0);
  a113=(a113+a117);
  a113=(a047?a113:0);
  a113=(a046?a113:0);
  a113=(a105?a113:0);
  a113=(a044?a113:0);
  a113=(a040?a113:0);
  a113=(a100?a113:0);
  a097=(a097+a113);
  a097=(a092?a097:0);
  a093=(a093+a097);
  a093=(a037?a093:0);
  a091=(a091+a093);
  a091=(a082?a091:0);
  a087=(a087+a091);
  a087=(a085?a087:0);
  a083=(a083+a087);
  a083=(a073?a083:0);
  a083=(a081?a083:0);
  a079=(a079+a083);
  a079=(a064?a079:0);
  a075=(a075+a079);
  a075=(a072?a075:0);
  a057=(a057+a075);
  a057=(a063?a057:0);
  a070=(a070+a057);
  a070=(a067?a070:0);
  a066=(a066+a070);
  a066=(a062?a066:0);
  a066=(a059?a066:0);
  a058=(a058+a066);
  if (res[0]!=0) res[0][1]=a058;
  a060=(a033?a060:0);
  a035=(a061?a035:0);
  a068=(a065?a068:0);
  a071=(a069?a071:0);
  a076=(a074?a076:0);
  a078=(a077?a078:0);
  a038=(a080?a038:0);
  a086=(a084?a086:0);
  a089=(a088?a089:0);
  a095=(a094?a095:0);
  a099=(a098?a099:0);
  a101=(a096?a101:0);
  a103=(a102?a103:0);
  a107=(a106?a107:0);
  a111=(a110?a111:0);
  a115=(a114?a115:0);
  a121=(a120?a121:0);
  a125=(a124?a125:0);
  a132=(a130?a132:0);
  a135=(a134?a135:0);
  a140=(a141?a140:0);
  a140=(a109?a140:0);
  a140=(a137?a140:0);
  a140=(a136?a140:0);
  a135=(a135+a140);
  a135=(a131?a135:0);
  a132=(a132+a135);
  a132=(a043?a132:0);
  a132=(a126?a132:0);
  a125=(a125+a132);
  a125=(a118?a125:0);
  a121=(a121+a125);
  a121=(a039?a121:0);
  a121=(a112?a121:0);
  a115=(a115+a121);
  a115=(a047?a115:0);
  a111=(a111+a115);
  a111=(a046?a111:0);
  a107=(a107+a111);
  a107=(a105?a107:0);
  a107=(a044?a107:0);
  a103=(a103+a107);
  a103=(a040?a103:0);
  a101=(a101+a103);
  a101=(a100?a101:0);
  a099=(a099+a101);
  a099=(a092?a099:0);
  a095=(a095+a099);
  a095=(a037?a095:0);
  a095=(a082?a095:0);
  a089=(a089+a095);
  a089=(a085?a089:0);
  a086=(a086+a089);
  a086=(a073?a086:0);
  a038=(a038+a086);
  a038=(a081?a038:0);
  a078=(a078+a038);
  a078=(a064?a078:0);
  a076=(a076+a078);
  a076=(a072?a076:0);
  a076=(a063?a076:0);
  a071=(a071+a076);
  a071=(a067?a071:0);
  a068=(a068+a071);
  a068=(a062?a068:0);
  a035=(a035+a068);
  a035=(a059?a035:0);
  a060=(a060+a035);
  if (res[0]!=0) res[0][2]=a060;
  a029=(a029*a058);
  a010=(a010*a060);
  a029=(a029+a010);
  a056=(a056+a029);
  if (res[1]!=0) res[1][0]=a056;
  a041=(a041*a058);
  a002=(a002*a060);
  a041=(a041+a002);
  a036=(a036-a041);
  if (res[1]!=0) res[1][1]=a036;
  a041=(a023*a058);
  a023=(a023*a060);
  a041=(a041+a023);
  a050=(a050+a041);
  if (res[1]!=0) res[1][2]=a050;
  a041=(a008*a058);
  a008=(a008*a060);
  a041=(a041+a008);
  a041=(a041-a052);
  if (res[1]!=0) res[1][3]=a041;
  a052=arg[5]? arg[5][0] : 0;
  if (res[2]!=0) res[2][0]=a052;
  a052=arg[5]? arg[5][1] : 0;
  if (res[2]!=0) res[2][1]=a052;
  a052=arg[5]? arg[5][2] : 0;
  if (res[2]!=0) res[2][2]=a052;
  a052=arg[0]? arg[0][18] : 0;
  a008=128.;
  a023=(a024!=a000);
  a024=casadi_fabs(a024);
  a024=(a024<a032);
  a028=casadi_fabs(a028);
  a028=(a028<a032);
  a009=casadi_fabs(a009);
  a009=(a009<a032);
  a019=casadi_fabs(a019);
  a019=(a019<a032);
  a001=casadi_fabs(a001);
  a001=(a001<a032);
  a014=casadi_fabs(a014);
  a014=(a014<a032);
  a005=casadi_fabs(a005);
  a005=(a005<a032);
  a003=casadi_fabs(a003);
  a003=(a003<a032);
  a049=(a049*a006);
  a049=(-a049);
  a004=(a004?a049:0);
  a004=casadi_fabs(a004);
  a004=(a004<a032);
  a011=(a022+a011);
  a011=casadi_fabs(a011);
  a011=(a011<a032);
  a013=(a013*a020);
  a026=(a026*a013);
  a022=(a022+a026);
  a022=casadi_fabs(a022);
  a022=(a022<a032);
  a051=casadi_fabs(a051);
  a051=(a051<a032);
  a048=casadi_fabs(a048);
  a048=(a048<a032);
  a055=casadi_fabs(a055);
  a055=(a055<a032);
  a007=casadi_fabs(a007);
  a007=(a007<a032);
  a007=(a007?a015:0);
  a055=(a055?a007:0);
  a048=(a048?a055:0);
  a051=(a051?a048:0);
  a022=(a022?a051:0);
  a011=(a011?a022:0);
  a004=(a004?a011:0);
  a003=(a003?a004:0);
  a005=(a005?a003:0);
  a014=(a014?a005:0);
  a014=(a009?a014:0);
  a014=(a028?a014:0);
  a001=(a001?a014:0);
  a019=(a019?a001:0);
  a009=(a009?a019:0);
  a028=(a028?a009:0);
  a024=(a024?a028:0);
  a023=(a023?a024:0);
  a023=(a015-a023);
  a008=(a008*a023);
  a052=(a052+a008);
  a008=arg[0]? arg[0][19] : 0;
  a052=(a052+a008);
  a052=(a052==a000);
  a033=(a033?a015:0);
  a061=(a061?a015:0);
  a065=(a065?a015:0);
  a069=(a069?a015:0);
  a018=(a018?a015:0);
  a074=(a074?a015:0);
  a077=(a077?a015:0);
  a080=(a080?a015:0);
  a084=(a084?a015:0);
  a088=(a088?a015:0);
  a090=(a090?a015:0);
  a094=(a094?a015:0);
  a098=(a098?a015:0);
  a096=(a096?a015:0);
  a102=(a102?a015:0);
  a104=(a104?a015:0);
  a106=(a106?a015:0);
  a110=(a110?a015:0);
  a114=(a114?a015:0);
  a116=(a116?a015:0);
  a120=(a120?a015:0);
  a124=(a124?a015:0);
  a122=(a122?a015:0);
  a130=(a130?a015:0);
  a134=(a134?a015:0);
  a128=(a128?a015:0);
  a108=(a108?a015:0);
  a141=(a141?a015:0);
  a109=(a109?a141:0);
  a108=(a108+a109);
  a137=(a137?a108:0);
  a128=(a128+a137);
  a136=(a136?a128:0);
  a134=(a134+a136);
  a131=(a131?a134:0);
  a130=(a130+a131);
  a043=(a043?a130:0);
  a122=(a122+a043);
  a126=(a126?a122:0);
  a124=(a124+a126);
  a118=(a118?a124:0);
  a120=(a120+a118);
  a039=(a039?a120:0);
  a116=(a116+a039);
  a112=(a112?a116:0);
  a114=(a114+a112);
  a047=(a047?a114:0);
  a110=(a110+a047);
  a046=(a046?a110:0);
  a106=(a106+a046);
  a105=(a105?a106:0);
  a104=(a104+a105);
  a044=(a044?a104:0);
  a102=(a102+a044);
  a040=(a040?a102:0);
  a096=(a096+a040);
  a100=(a100?a096:0);
  a098=(a098+a100);
  a092=(a092?a098:0);
  a094=(a094+a092);
  a037=(a037?a094:0);
  a090=(a090+a037);
  a082=(a082?a090:0);
  a088=(a088+a082);
  a085=(a085?a088:0);
  a084=(a084+a085);
  a073=(a073?a084:0);
  a080=(a080+a073);
  a081=(a081?a080:0);
  a077=(a077+a081);
  a064=(a064?a077:0);
  a074=(a074+a064);
  a072=(a072?a074:0);
  a018=(a018+a072);
  a063=(a063?a018:0);
  a069=(a069+a063);
  a067=(a067?a069:0);
  a065=(a065+a067);
  a062=(a062?a065:0);
  a061=(a061+a062);
  a059=(a059?a061:0);
  a033=(a033+a059);
  a033=(a033==a015);
  a033=(!a033);
  a015=9.;
  a033=(a033?a015:0);
  a015=(a033==a000);
  a059=arg[0]? arg[0][20] : 0;
  a061=(a031<=a058);
  a062=(a031<=a056);
  a056=(a017*a056);
  a056=(a053+a056);
  a065=1.0000000000000001e-09;
  a056=(a056+a065);
  a058=(a058<=a056);
  a056=(a031<=a060);
  a067=(a031<=a036);
  a017=(a017*a036);
  a053=(a053+a017);
  a053=(a053+a065);
  a060=(a060<=a053);
  a050=(a000<a050);
  a031=(a031<=a041);
  a031=(!a031);
  a041=8.;
  a031=(a031?a041:0);
  a031=(a050?a031:0);
  a050=(!a050);
  a041=7.;
  a050=(a050?a041:0);
  a031=(a031+a050);
  a031=(a060?a031:0);
  a060=(!a060);
  a050=6.;
  a060=(a060?a050:0);
  a031=(a031+a060);
  a031=(a067?a031:0);
  a067=(!a067);
  a060=5.;
  a067=(a067?a060:0);
  a031=(a031+a067);
  a031=(a056?a031:0);
  a056=(!a056);
  a067=4.;
  a056=(a056?a067:0);
  a031=(a031+a056);
  a031=(a058?a031:0);
  a058=(!a058);
  a058=(a058?a050:0);
  a031=(a031+a058);
  a031=(a062?a031:0);
  a062=(!a062);
  a062=(a062?a060:0);
  a031=(a031+a062);
  a031=(a061?a031:0);
  a061=(!a061);
  a061=(a061?a067:0);
  a031=(a031+a061);
  a059=(a059?a031:0);
  a031=arg[0]? arg[0][21] : 0;
  a059=(a059+a031);
  a059=(a015?a059:0);
  a015=(!a015);
  a015=(a015?a033:0);
  a059=(a059+a015);
  a059=(a059==a000);
  a052=(a052&&a059);
  if (res[3]!=0) res[3][0]=a052;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f128(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_zero_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_C_rocker_forward_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_zero_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "H";
    case 7: return "friction";
    case 8: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "ok";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s4;
    case 4: return casadi_s3;
    case 5: return casadi_s7;
    case 6: return casadi_s3;
    case 7: return casadi_s3;
    case 8: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    case 2: return casadi_s1;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* map4096_min_preload_zero_C_rocker_forward:(c[22x4096],geom[7x4096],loads[3x4096],spring[2x4096],cohesion[1x4096],flat[6x4096],H[1x4096],friction[1x4096],face_friction[1x4096])->(x[3x4096],q[4x4096],flat_loads[3x4096],ok[1x4096]) */
static int casadi_f129(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+4;
  for (i=0; i<4; ++i) res1[i]=res[i];
  for (i=0; i<4096; ++i) {
    if (casadi_f128(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f129(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_zero_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_zero_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map4096_min_preload_zero_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_zero_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map4096_min_preload_zero_C_rocker_forward_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real map4096_min_preload_zero_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_zero_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "H";
    case 7: return "friction";
    case 8: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map4096_min_preload_zero_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "ok";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_zero_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s69;
    case 1: return casadi_s22;
    case 2: return casadi_s12;
    case 3: return casadi_s35;
    case 4: return casadi_s13;
    case 5: return casadi_s15;
    case 6: return casadi_s13;
    case 7: return casadi_s13;
    case 8: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map4096_min_preload_zero_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s12;
    case 1: return casadi_s23;
    case 2: return casadi_s12;
    case 3: return casadi_s13;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 143;
  return 0;
}

CASADI_SYMBOL_EXPORT int map4096_min_preload_zero_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 143*sizeof(casadi_real);
  return 0;
}

/* map128_min_preload_zero_C_rocker_forward:(c[22x128],geom[7x128],loads[3x128],spring[2x128],cohesion[1x128],flat[6x128],H[1x128],friction[1x128],face_friction[1x128])->(x[3x128],q[4x128],flat_loads[3x128],ok[1x128]) */
static int casadi_f130(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_int i;
  casadi_real* *res1;
  const casadi_real* *arg1;
  arg1 = arg+9;
  for (i=0; i<9; ++i) arg1[i]=arg[i];
  res1 = res+4;
  for (i=0; i<4; ++i) res1[i]=res[i];
  for (i=0; i<128; ++i) {
    if (casadi_f128(arg1, res1, iw, w, 0)) return 1;
    if (arg1[0]) arg1[0]+=22;
    if (arg1[1]) arg1[1]+=7;
    if (arg1[2]) arg1[2]+=3;
    if (arg1[3]) arg1[3]+=2;
    if (arg1[4]) arg1[4]+=1;
    if (arg1[5]) arg1[5]+=6;
    if (arg1[6]) arg1[6]+=1;
    if (arg1[7]) arg1[7]+=1;
    if (arg1[8]) arg1[8]+=1;
    if (res1[0]) res1[0]+=3;
    if (res1[1]) res1[1]+=4;
    if (res1[2]) res1[2]+=3;
    if (res1[3]) res1[3]+=1;
  }
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_C_rocker_forward(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f130(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_C_rocker_forward_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void map128_min_preload_zero_C_rocker_forward_release(int mem) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_zero_C_rocker_forward_incref(void) {
}

CASADI_SYMBOL_EXPORT void map128_min_preload_zero_C_rocker_forward_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_zero_C_rocker_forward_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int map128_min_preload_zero_C_rocker_forward_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real map128_min_preload_zero_C_rocker_forward_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_zero_C_rocker_forward_name_in(casadi_int i) {
  switch (i) {
    case 0: return "c";
    case 1: return "geom";
    case 2: return "loads";
    case 3: return "spring";
    case 4: return "cohesion";
    case 5: return "flat";
    case 6: return "H";
    case 7: return "friction";
    case 8: return "face_friction";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* map128_min_preload_zero_C_rocker_forward_name_out(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "q";
    case 2: return "flat_loads";
    case 3: return "ok";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_zero_C_rocker_forward_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s70;
    case 1: return casadi_s25;
    case 2: return casadi_s16;
    case 3: return casadi_s40;
    case 4: return casadi_s17;
    case 5: return casadi_s19;
    case 6: return casadi_s17;
    case 7: return casadi_s17;
    case 8: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* map128_min_preload_zero_C_rocker_forward_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s16;
    case 1: return casadi_s26;
    case 2: return casadi_s16;
    case 3: return casadi_s17;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_C_rocker_forward_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18;
  if (sz_res) *sz_res = 8;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 143;
  return 0;
}

CASADI_SYMBOL_EXPORT int map128_min_preload_zero_C_rocker_forward_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 18*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 8*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 143*sizeof(casadi_real);
  return 0;
}

/* min_preload_zero_C_rocker_forward_consts:(geom[7],loads[3],spring[2],cohesion,flat[6])->(c[22]) */
static int casadi_f131(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[0]? arg[0][5] : 0;
  a01=sin(a00);
  a02=arg[0]? arg[0][1] : 0;
  a01=(a01*a02);
  a01=(-a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=cos(a00);
  a04=(a02*a04);
  a04=(a03-a04);
  a01=atan2(a01,a04);
  a04=(a00-a01);
  a05=cos(a04);
  a06=(a05*a02);
  if (res[0]!=0) res[0][0]=a06;
  a07=arg[0]? arg[0][6] : 0;
  a08=sin(a07);
  a09=arg[0]? arg[0][3] : 0;
  a10=(a08*a09);
  a11=arg[0]? arg[0][2] : 0;
  a12=cos(a07);
  a12=(a09*a12);
  a12=(a11-a12);
  a10=atan2(a10,a12);
  a13=(a01-a00);
  a13=sin(a13);
  a13=(a02*a13);
  a12=casadi_sq(a12);
  a08=casadi_sq(a08);
  a14=casadi_sq(a09);
  a08=(a08*a14);
  a12=(a12+a08);
  a12=sqrt(a12);
  a13=(a13/a12);
  a12=asin(a13);
  a10=(a10-a12);
  a12=-3.1415926535897931e+00;
  a10=(a10+a12);
  a08=(a10+a07);
  a14=(-a08);
  a14=sin(a14);
  a15=(a14*a09);
  if (res[0]!=0) res[0][1]=a15;
  a15=cos(a01);
  a16=(a15*a03);
  if (res[0]!=0) res[0][2]=a16;
  a17=(-a10);
  a17=sin(a17);
  a17=(a11*a17);
  if (res[0]!=0) res[0][3]=a17;
  a17=arg[0]? arg[0][4] : 0;
  a18=(a16*a17);
  if (res[0]!=0) res[0][4]=a18;
  a18=casadi_sq(a17);
  if (res[0]!=0) res[0][5]=a18;
  a08=cos(a08);
  a18=(a08*a09);
  if (res[0]!=0) res[0][6]=a18;
  a10=cos(a10);
  a10=(a11*a10);
  if (res[0]!=0) res[0][7]=a10;
  a19=(a06*a17);
  if (res[0]!=0) res[0][8]=a19;
  a14=(a14*a09);
  if (res[0]!=0) res[0][9]=a14;
  if (res[0]!=0) res[0][10]=a05;
  a04=sin(a04);
  a04=(a02*a04);
  a04=(a17+a04);
  if (res[0]!=0) res[0][11]=a04;
  a01=(-a01);
  a01=sin(a01);
  a01=(a03*a01);
  a17=(a17+a01);
  if (res[0]!=0) res[0][12]=a17;
  a17=arg[1]? arg[1][0] : 0;
  a01=arg[1]? arg[1][2] : 0;
  a01=(a17*a01);
  a04=arg[1]? arg[1][1] : 0;
  a10=(a10-a18);
  a10=(a04*a10);
  a01=(a01+a10);
  a08=(a08*a17);
  a08=(a08*a09);
  a01=(a01-a08);
  if (res[0]!=0) res[0][13]=a01;
  a16=(a16-a06);
  if (res[0]!=0) res[0][14]=a16;
  a16=(a05*a04);
  a16=(a16*a02);
  a15=(a15*a04);
  a15=(a15*a03);
  a16=(a16+a15);
  if (res[0]!=0) res[0][15]=a16;
  a16=3.;
  a04=(a16*a04);
  a17=(a17+a04);
  if (res[0]!=0) res[0][16]=a17;
  a05=(a05*a01);
  if (res[0]!=0) res[0][17]=a05;
  a13=casadi_fabs(a13);
  a05=1.;
  a13=(a13<=a05);
  a13=(!a13);
  a01=2.;
  a13=(a13?a01:0);
  if (res[0]!=0) res[0][18]=a13;
  a13=256.;
  a01=arg[2]? arg[2][0] : 0;
  a17=0.;
  a01=(a01==a17);
  a04=(a01?a05:0);
  a01=(!a01);
  a12=(a07+a12);
  a15=sin(a00);
  a15=(a15*a02);
  a15=(-a15);
  a06=cos(a00);
  a06=(a02*a06);
  a03=(a03-a06);
  a15=atan2(a15,a03);
  a00=(a15-a00);
  a00=sin(a00);
  a02=(a02*a00);
  a00=cos(a07);
  a00=(a09*a00);
  a11=(a11-a00);
  a00=casadi_sq(a11);
  a07=sin(a07);
  a03=casadi_sq(a07);
  a06=casadi_sq(a09);
  a03=(a03*a06);
  a00=(a00+a03);
  a00=sqrt(a00);
  a02=(a02/a00);
  a02=asin(a02);
  a07=(a07*a09);
  a07=atan2(a07,a11);
  a02=(a02-a07);
  a12=(a12-a02);
  a12=(a12-a15);
  a12=casadi_fabs(a12);
  a15=casadi_inf;
  a12=(a12<a15);
  a12=(a12?a05:0);
  a01=(a01?a12:0);
  a04=(a04+a01);
  a05=(a05-a04);
  a13=(a13*a05);
  if (res[0]!=0) res[0][19]=a13;
  a13=arg[4]? arg[4][0] : 0;
  a13=(a17<a13);
  a05=arg[4]? arg[4][1] : 0;
  a05=(a17<a05);
  a13=(a13&&a05);
  a05=arg[4]? arg[4][2] : 0;
  a17=(a17<a05);
  a13=(a13&&a17);
  if (res[0]!=0) res[0][20]=a13;
  a13=(!a13);
  a13=(a13?a16:0);
  if (res[0]!=0) res[0][21]=a13;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_consts(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f131(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_consts_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void min_preload_zero_C_rocker_forward_consts_release(int mem) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_C_rocker_forward_consts_incref(void) {
}

CASADI_SYMBOL_EXPORT void min_preload_zero_C_rocker_forward_consts_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_C_rocker_forward_consts_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int min_preload_zero_C_rocker_forward_consts_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real min_preload_zero_C_rocker_forward_consts_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_C_rocker_forward_consts_name_in(casadi_int i) {
  switch (i) {
    case 0: return "geom";
    case 1: return "loads";
    case 2: return "spring";
    case 3: return "cohesion";
    case 4: return "flat";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* min_preload_zero_C_rocker_forward_consts_name_out(casadi_int i) {
  switch (i) {
    case 0: return "c";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_C_rocker_forward_consts_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s4;
    case 3: return casadi_s3;
    case 4: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* min_preload_zero_C_rocker_forward_consts_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s68;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_consts_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int min_preload_zero_C_rocker_forward_consts_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


